// ProgressBar off a terminal: one plain line per report (throttled), and a final line.
#include "usv/cli/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace usv::cli {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) text += buf;
  return text;
}

TEST(ProgressBar, WritesPlainLinesWhenNotOnATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(200, "steps", f);
    EXPECT_FALSE(bar.interactive());
    bar.update(50, "return -3.0");  // the first report is drawn at once
    bar.update(60);                 // within the ten-second throttle: not drawn
    bar.finish("done");
    bar.finish("twice");  // a second finish draws nothing
  }
  const std::string text = contents(f);
  std::fclose(f);
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find("\x1b["), std::string::npos) << text;
  ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_EQ(text.rfind(" 25% 50/200 steps", 0), 0u) << text;
  EXPECT_NE(text.find("return -3.0"), std::string::npos) << text;
  EXPECT_NE(text.find("100% 200/200 steps"), std::string::npos) << text;
  EXPECT_NE(text.find("done"), std::string::npos) << text;
  EXPECT_EQ(text.find("twice"), std::string::npos) << text;
}

TEST(ProgressBar, ATotalOfZeroIsTreatedAsOneAndDoesNotDivideByZero) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressBar bar(0, "episodes", f);
  bar.finish();
  const std::string text = contents(f);
  std::fclose(f);
  EXPECT_NE(text.find("100% 1/1 episodes"), std::string::npos) << text;
}

}  // namespace
}  // namespace usv::cli
