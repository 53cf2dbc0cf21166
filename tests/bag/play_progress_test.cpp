// The playback progress line of `usv bag play`: what it writes in a log and on a terminal.
#include "usv/bag/play_progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

using usv::bag::PlaybackProgressLine;
using usv::bag::PlayProgress;

// What the line wrote into a temporary file.
std::string written(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}

PlayProgress at(double played_s, double total_s, int pass = 1) {
  PlayProgress p;
  p.log_time = 1'000'000'000ull + static_cast<std::uint64_t>(played_s * 1e9);
  p.played_s = played_s;
  p.total_s = total_s;
  p.pass = pass;
  return p;
}

TEST(PlaybackProgressLine, ALogGetsTheFirstSampleThenALineEveryTenSecondsAndTheEndOfEachPass) {
  std::FILE* f = std::tmpfile();
  PlaybackProgressLine line(f, /*terminal=*/false);
  line.update(at(0, 2.5));
  line.update(at(1, 2.5));  // within ten seconds of the first line: not written
  PlayProgress done = at(2.5, 2.5);
  done.pass_done = true;
  line.update(done);
  line.end();  // the pass finished: nothing more
  EXPECT_EQ(written(f),
            "[RUNNING]  Bag Time 1.000000  Duration 0.000/2.500 s\n"
            "[DONE]  Bag Time 3.500000  Duration 2.500/2.500 s\n");
  std::fclose(f);
}

TEST(PlaybackProgressLine, AStoppedPassEndsAsStoppedAndLaterPassesAreCounted) {
  std::FILE* f = std::tmpfile();
  PlaybackProgressLine line(f, /*terminal=*/false);
  line.update(at(0.5, 2, 2));
  line.end();
  EXPECT_EQ(written(f),
            "[RUNNING]  Bag Time 1.500000  Duration 0.500/2.000 s  pass 2\n"
            "[STOPPED]  Bag Time 1.500000  Duration 0.500/2.000 s  pass 2\n");
  std::fclose(f);
}

TEST(PlaybackProgressLine, AFileWithoutASummaryShowsThePlayedSecondsOnly) {
  std::FILE* f = std::tmpfile();
  PlaybackProgressLine line(f, /*terminal=*/false);
  line.update(at(0.25, 0));
  EXPECT_EQ(written(f), "[RUNNING]  Bag Time 1.250000  Duration 0.250 s\n");
  std::fclose(f);
}

TEST(PlaybackProgressLine, ATerminalRedrawsOneLineInPlaceAndEndsItOnce) {
  std::FILE* f = std::tmpfile();
  PlaybackProgressLine line(f, /*terminal=*/true);
  line.update(at(0, 1));
  PlayProgress done = at(1, 1);
  done.pass_done = true;
  line.update(done);
  EXPECT_EQ(written(f),
            "\r[RUNNING]  Bag Time 1.000000  Duration 0.000/1.000 s\x1b[K"
            "\r[DONE]  Bag Time 2.000000  Duration 1.000/1.000 s\x1b[K\n");
  std::fclose(f);
}

TEST(PlaybackProgressLine, NothingIsWrittenBeforeTheFirstSample) {
  std::FILE* f = std::tmpfile();
  PlaybackProgressLine line(f, /*terminal=*/false);
  line.end();  // a player stopped during discovery
  EXPECT_EQ(written(f), "");
  std::fclose(f);
}

}  // namespace
