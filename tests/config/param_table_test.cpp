// The parameter table: one declaration per parameter gives reading, checking, JSON and
// the listing.
#include "usv/config/param_table.hpp"

#include <gtest/gtest.h>

namespace usv::config {
namespace {

enum class Shape { kRound, kSquare };

struct Inner {
  int width = 3;
};

struct Settings {
  int n_envs = 10;
  double gamma = 0.99;
  double tau = 1.0;
  bool verbose = false;
  std::string name = "run";
  std::vector<int> hidden{64, 64};
  int coarse = 0;
  Shape shape = Shape::kRound;
  Inner inner;
};

ParamTable<Settings> table() {
  ParamTable<Inner> inner;
  inner.add("width", &Inner::width, "cells", Range::between(1, 2));
  ParamTable<Settings> t;
  t.add("n_envs", &Settings::n_envs, "parallel envs", Range::positive())
      .add("gamma", &Settings::gamma, "discount", Range::between(0, 1))
      .add("tau", &Settings::tau, "Polyak factor", Range::above_up_to(0, 1))
      .add("verbose", &Settings::verbose, "say more")
      .add("name", &Settings::name, "what to call it")
      .add("hidden", &Settings::hidden, "layer widths", Range::positive())
      .add("coarse", &Settings::coarse, "block size", Range::between(2, 16).or_off(0))
      .written_if([](const Settings& s) { return s.coarse != 0; })
      .add_choice("shape", &Settings::shape, {{"round", Shape::kRound}, {"square", Shape::kSquare}},
                  "outline")
      .section("inner", &Settings::inner, inner, "a nested block");
  return t;
}

ConfigNode yaml(const std::string& text) { return ConfigNode::load_string(text, "test.yaml"); }

// The message of the ConfigError reading `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    table().read(yaml(text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTable, ReadsEveryKindOfValue) {
  const Settings s = table().read(
      yaml("n_envs: 4\ngamma: 0.5\ntau: 0.005\nverbose: true\nname: x\nhidden: [8, 16]\ncoarse: 4\n"
           "shape: square\ninner: {width: 2}\n"));
  EXPECT_EQ(s.n_envs, 4);
  EXPECT_DOUBLE_EQ(s.gamma, 0.5);
  EXPECT_DOUBLE_EQ(s.tau, 0.005);
  EXPECT_TRUE(s.verbose);
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.hidden, (std::vector<int>{8, 16}));
  EXPECT_EQ(s.coarse, 4);
  EXPECT_EQ(s.shape, Shape::kSquare);
  EXPECT_EQ(s.inner.width, 2);
}

TEST(ParamTable, AbsentKeysKeepTheirDefaults) {
  const Settings s = table().read(yaml("gamma: 0.9\n"));
  EXPECT_EQ(s.n_envs, 10);
  EXPECT_EQ(s.hidden, (std::vector<int>{64, 64}));
  EXPECT_EQ(s.inner.width, 3);
}

TEST(ParamTable, AnUnknownKeyIsNamedWithTheFileAndTheKnownKeys) {
  const auto msg = error_of("n_env: 4\n");
  EXPECT_NE(msg.find("test.yaml: n_env: unknown key (known keys: n_envs, gamma,"),
            std::string::npos)
      << msg;
  EXPECT_NE(error_of("inner: {height: 1}\n").find("test.yaml: inner.height: unknown key"),
            std::string::npos);
}

TEST(ParamTable, AnOutOfRangeValueNamesKeyValueAndRange) {
  EXPECT_EQ(error_of("n_envs: -5\n"), "test.yaml: n_envs: must be positive, got -5");
  EXPECT_EQ(error_of("gamma: 1.5\n"), "test.yaml: gamma: must be 0..1, got 1.5");
  EXPECT_EQ(error_of("tau: 0\n"), "test.yaml: tau: must be in (0, 1], got 0");
  EXPECT_EQ(error_of("coarse: 1\n"), "test.yaml: coarse: must be 0 (off) or 2..16, got 1");
  EXPECT_EQ(error_of("hidden: [8, 0]\n"), "test.yaml: hidden: every value must be positive, got 0");
  EXPECT_EQ(error_of("inner: {width: 3}\n"), "test.yaml: inner.width: must be 1 or 2, got 3");
  EXPECT_EQ(error_of("gamma: .nan\n"), "test.yaml: gamma: must be 0..1, got nan");
}

TEST(ParamTable, AWrongTypeOrAnUnknownChoiceIsNamed) {
  EXPECT_EQ(error_of("n_envs: many\n"), "test.yaml: n_envs: expected an integer, found \"many\"");
  EXPECT_EQ(error_of("shape: oval\n"),
            "test.yaml: shape: unknown shape \"oval\" (known: round, square)");
}

TEST(ParamTable, ARequiredKeyMustBeGiven) {
  ParamTable<Settings> t;
  t.add("name", &Settings::name, "what to call it").required();
  try {
    t.read(yaml("{}\n"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "test.yaml: name: missing required key (expected a string)");
  }
}

TEST(ParamTable, OnlyWhenRejectsAKeyItsConditionExcludes) {
  ParamTable<Settings> t;
  t.add_choice("shape", &Settings::shape, {{"round", Shape::kRound}, {"square", Shape::kSquare}},
               "outline")
      .add("coarse", &Settings::coarse, "block size")
      .only_when([](const Settings& s) { return s.shape == Shape::kSquare; }, "for squares only");
  EXPECT_EQ(t.read(yaml("shape: square\ncoarse: 3\n")).coarse, 3);
  try {
    t.read(yaml("shape: round\ncoarse: 3\n"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "test.yaml: coarse: is for squares only");
  }
  EXPECT_FALSE(t.to_json(Settings{}).contains("coarse"));
}

TEST(ParamTable, ChecksRulesOverSeveralKeysAfterReading) {
  auto t = table();
  t.check([](const ConfigNode& n, const Settings& s) {
    if (s.n_envs > s.inner.width) n.fail("n_envs", "more envs than width");
  });
  EXPECT_THROW(t.read(yaml("n_envs: 4\n")), ConfigError);
  EXPECT_NO_THROW(t.read(yaml("n_envs: 2\ninner: {width: 2}\n")));
}

TEST(ParamTable, AlsoAllowedKeysAreLeftToTheCaller) {
  EXPECT_NO_THROW(table().read(yaml("plugin: x\n"), {"plugin"}));
  EXPECT_THROW(table().read(yaml("plugin: x\n")), ConfigError);
}

TEST(ParamTable, ToJsonWritesEveryKeyAndReadsBackTheSame) {
  Settings s;
  s.n_envs = 7;
  s.shape = Shape::kSquare;
  s.inner.width = 1;
  const auto j = table().to_json(s);
  EXPECT_EQ(j, nlohmann::json::parse(R"({"n_envs": 7, "gamma": 0.99, "tau": 1.0,
      "verbose": false, "name": "run", "hidden": [64, 64], "shape": "square",
      "inner": {"width": 1}})"));  // coarse is 0: not written
  const Settings back = table().read(ConfigNode(YAML::Load(j.dump()), "json", ""));
  EXPECT_EQ(table().to_json(back), j);
  s.coarse = 4;
  EXPECT_EQ(table().to_json(s).at("coarse"), 4);
}

TEST(ParamTable, ListsEveryParameterWithDefaultRangeAndDoc) {
  const auto rows = table().list();
  ASSERT_EQ(rows.size(), 10u);  // 8 values, the section and its key
  EXPECT_EQ(rows[0].key, "n_envs");
  EXPECT_EQ(rows[0].type, "integer");
  EXPECT_EQ(rows[0].default_value, "10");
  EXPECT_EQ(rows[0].range, "positive");
  EXPECT_EQ(rows[0].doc, "parallel envs");
  EXPECT_EQ(rows[5].type, "list of integers");
  EXPECT_EQ(rows[5].default_value, "[64,64]");
  EXPECT_EQ(rows[7].range, "round | square");
  EXPECT_EQ(rows[7].default_value, "\"round\"");
  EXPECT_EQ(rows[8].type, "section");
  EXPECT_EQ(rows[9].key, "inner.width");
  EXPECT_EQ(rows[9].range, "1 or 2");
  const std::string text = format_params(rows);
  EXPECT_NE(text.find("n_envs       integer           10"), std::string::npos) << text;
}

}  // namespace
}  // namespace usv::config
