// ArgParser: what each kind of argument reads as, and the usage errors a user sees.
#include "usv/cli/args.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace usv::cli {
namespace {

ArgParser eval_like_parser() {
  ArgParser p("usv eval", "Runs a planner over episodes in process.");
  p.option("--episodes", "N", "how many episodes", "5");
  p.option("--planner", "TYPE", "planner type", std::nullopt, true);
  p.option("--ratio", "X", "a number");
  p.multi_option("--topic", "NAME", "a topic");
  p.flag("--verbose", "print every step");
  return p;
}

// The message of the UsageError that parsing and reading `args` throws.
std::string usage_error(const std::vector<std::string>& args, const char* read = nullptr) {
  ArgParser p = eval_like_parser();
  try {
    p.parse(args);
    if (read) (void)p.get_int_at_least(read, 1);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ArgParser, ReadsGivenValuesAndFallsBackToDefaults) {
  ArgParser p = eval_like_parser();
  p.parse({"--planner", "astar", "--ratio=0.5", "--topic", "a", "--topic", "b", "--verbose"});
  EXPECT_EQ(p.get("--planner"), "astar");
  EXPECT_EQ(p.get_int_at_least("--episodes", 1), 5);
  EXPECT_DOUBLE_EQ(p.get_double("--ratio"), 0.5);
  EXPECT_EQ(p.get_all("--topic"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(p.flag_set("--verbose"));
  EXPECT_FALSE(p.has("--nothing"));
}

// A count past INT_MAX used to be cast to int and wrap round (10000000000 -> 1410065408).
TEST(ArgParser, AnIntOptionBeyondItsRangeIsAUsageError) {
  ArgParser p = eval_like_parser();
  p.parse({"--planner", "astar", "--episodes", "10000000000"});
  try {
    (void)p.get_int_in("--episodes", 1);
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--episodes: must be at most 2147483647, got 10000000000"),
              std::string::npos)
        << e.what();
  }
  ArgParser q = eval_like_parser();
  q.parse({"--planner", "astar", "--episodes", "7"});
  EXPECT_EQ(q.get_int_in("--episodes", 1, 7), 7);
  EXPECT_THROW((void)q.get_int_in("--episodes", 1, 6), UsageError);
  EXPECT_THROW((void)q.get_int_in("--episodes", 8), UsageError);
}

// `usv eval --json /tmp` ran every episode and then could not write: a file option is checked
// before the work, for a folder where the file goes and a file where a folder goes.
TEST(ArgParser, AnOutputFileThatCannotBeWrittenIsAUsageErrorBeforeAnyWork) {
  usv::testing::TempDir dir;
  std::ofstream(dir.file("afile")) << "x";
  const auto error = [&](const std::string& value) -> std::string {
    ArgParser p("usv eval", "Runs a planner.");
    p.option("--json", "OUT.json", "where to write");
    p.parse({"--json", value});
    try {
      (void)p.get_output_file("--json");
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error(dir.path().string())
                .find("--json: " + dir.path().string() + " is a folder; expected a file to write"),
            std::string::npos);
  EXPECT_NE(error(dir.file("new") + "/").find("is a folder"), std::string::npos);
  EXPECT_NE(error(dir.file("afile") + "/sub/x.json")
                .find("--json: " + dir.file("afile") + " is a file, not a folder"),
            std::string::npos);
  EXPECT_NE(error("").find("--json: expected a file to write, got an empty name"),
            std::string::npos);
  EXPECT_EQ(error(dir.file("new/sub/x.json")), "");  // its folders are made when it is written
  EXPECT_EQ(error(dir.file("afile")), "");           // an existing file is written over
  ArgParser none("usv eval", "Runs a planner.");
  none.option("--json", "OUT.json", "where to write");
  none.parse(std::vector<std::string>{});
  EXPECT_EQ(none.get_output_file("--json"), std::nullopt);
}

TEST(ArgParser, ANumberOptionBeyondItsRangeIsAUsageError) {
  ArgParser p = eval_like_parser();
  p.parse({"--planner", "astar", "--ratio", "1e300"});
  try {
    (void)p.get_double_in("--ratio", 0, 86400);
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--ratio: expected a number from 0 to 86400, got 1e300"),
              std::string::npos)
        << e.what();
  }
  ArgParser q = eval_like_parser();
  q.parse({"--planner", "astar", "--ratio", "0.5"});
  EXPECT_DOUBLE_EQ(q.get_double_in("--ratio", 0, 1), 0.5);
  EXPECT_THROW((void)q.get_double_in("--ratio", 0.6, 1), UsageError);
}

TEST(ArgParser, AnOptionWithoutDefaultThatWasNotGivenIsAbsent) {
  ArgParser p = eval_like_parser();
  p.parse({"--planner", "astar"});
  EXPECT_FALSE(p.has("--ratio"));
  EXPECT_FALSE(p.get_optional("--ratio").has_value());
  EXPECT_FALSE(p.flag_set("--verbose"));
}

TEST(ArgParser, NegativeNumbersAreValuesNotOptions) {
  ArgParser p = eval_like_parser();
  p.parse({"--planner", "astar", "--ratio", "-2.5"});
  EXPECT_DOUBLE_EQ(p.get_double("--ratio"), -2.5);
}

TEST(ArgParser, UsageErrorsNameTheProgramTheOptionAndTheValue) {
  EXPECT_EQ(usage_error({"--planner", "a", "--epsiodes", "3"}),
            "usv eval: unknown option --epsiodes (see usv eval --help)");
  EXPECT_EQ(usage_error({}), "usv eval: missing required option --planner TYPE (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner"}), "usv eval: --planner needs a value (TYPE) (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner", "a", "--planner", "b"}),
            "usv eval: --planner given twice (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner", "a", "--verbose=yes"}),
            "usv eval: --verbose takes no value (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner", "a", "stray"}),
            "usv eval: unexpected argument \"stray\" (see usv eval --help)");
}

TEST(ArgParser, IntegersAreCheckedForSyntaxAndLowerBound) {
  EXPECT_EQ(usage_error({"--planner", "a", "--episodes", "abc"}, "--episodes"),
            "usv eval: --episodes: expected an integer, got \"abc\" (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner", "a", "--episodes", "3x"}, "--episodes"),
            "usv eval: --episodes: expected an integer, got \"3x\" (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner", "a", "--episodes", "0"}, "--episodes"),
            "usv eval: --episodes: must be at least 1, got 0 (see usv eval --help)");
  EXPECT_EQ(usage_error({"--planner", "a", "--episodes", "99999999999999999999"}, "--episodes"),
            "usv eval: --episodes: expected an integer, got \"99999999999999999999\" (see usv eval "
            "--help)");
}

TEST(ArgParser, NumbersMustBeFinite) {
  for (const char* bad : {"nan", "inf", "", "1.5.2"}) {
    ArgParser p = eval_like_parser();
    p.parse({"--planner", "a", "--ratio", bad});
    EXPECT_THROW((void)p.get_double("--ratio"), UsageError) << bad;
  }
}

TEST(ArgParser, BooleansAreTrueOrFalseAndAnythingElseNamesTheValue) {
  ArgParser p = eval_like_parser();
  p.parse({"--planner", "a", "--ratio", "true"});
  EXPECT_TRUE(p.get_bool("--ratio"));
  ArgParser q = eval_like_parser();
  q.parse({"--planner", "a", "--ratio", "false"});
  EXPECT_FALSE(q.get_bool("--ratio"));
  ArgParser r = eval_like_parser();
  r.parse({"--planner", "a", "--ratio", "yes"});
  try {
    (void)r.get_bool("--ratio");
    FAIL() << "yes was taken as a boolean";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "usv eval: --ratio: expected true or false, got \"yes\" (see usv eval --help)");
  }
}

TEST(ArgParser, PositionalsFillInOrderAndTheRestIsCollected) {
  ArgParser p("usv bag record", "Records topics.");
  p.positional("OUT", "output file");
  p.rest("TOPIC", "topics");
  p.parse({"run.mcap", "/usv/state", "/usv/cmd"});
  EXPECT_EQ(p.get("OUT"), "run.mcap");
  EXPECT_EQ(p.rest_values(), (std::vector<std::string>{"/usv/state", "/usv/cmd"}));

  ArgParser q("usv bag info", "Summarises a file.");
  q.positional("FILE", "the file");
  try {
    q.parse(std::vector<std::string>{});
    FAIL() << "a missing positional was accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "usv bag info: missing FILE (see usv bag info --help)");
  }
}

TEST(ArgParser, HelpListsEveryOptionWithItsDefaultAndThrowsHelpRequested) {
  ArgParser p = eval_like_parser();
  const std::string help = p.help();
  EXPECT_NE(help.find("usage: usv eval [options]"), std::string::npos) << help;
  EXPECT_NE(help.find("--episodes N\n      how many episodes (default: 5)"), std::string::npos) << help;
  EXPECT_NE(help.find("--planner TYPE\n      planner type (required)"), std::string::npos) << help;
  EXPECT_NE(help.find("--topic NAME\n      a topic (may repeat)"), std::string::npos) << help;
  ::testing::internal::CaptureStdout();
  EXPECT_THROW(p.parse({"--help"}), HelpRequested);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), help);
}

}  // namespace
}  // namespace usv::cli
