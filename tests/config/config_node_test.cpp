// ConfigNode: typed reads, and errors that say "file: key: what was expected, what was found".
#include "usv/config/config_node.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "support/error_of.hpp"

namespace usv::config {
namespace {

// The message of the ConfigError `f` throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  return usv::testing::error_of<ConfigError>(std::forward<F>(f));
}

const char* const kText = R"(
name: zhoushan
cell_m: 20.5
episodes: 7
use_radar: true
radar: {radius_cells: 4}
weights: [1.0, 2.5]
charts:
  - {file: a.yaml}
  - {file: b.yaml}
empty:
)";

TEST(ConfigNode, ReadsTypedValuesAndFallsBackForAbsentOrNullKeys) {
  const auto c = ConfigNode::load_string(kText, "test.yaml");
  EXPECT_EQ(c.required<std::string>("name"), "zhoushan");
  EXPECT_DOUBLE_EQ(c.required<double>("cell_m"), 20.5);
  EXPECT_EQ(c.required<int>("episodes"), 7);
  EXPECT_TRUE(c.required<bool>("use_radar"));
  EXPECT_EQ(c.required<std::vector<double>>("weights"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(c.child("radar").required<int>("radius_cells"), 4);
  EXPECT_EQ(c.optional<int>("missing", 3), 3);
  EXPECT_EQ(c.optional<int>("empty", 3), 3);  // `key:` with no value counts as absent
  EXPECT_FALSE(c.optional_child("missing").has_value());
  const auto charts = c.elements("charts");
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(charts[1].required<std::string>("file"), "b.yaml");
}

TEST(ConfigNode, ErrorsNameTheFileTheKeyPathAndWhatWasFound) {
  const auto c = ConfigNode::load_string(kText, "test.yaml");
  EXPECT_EQ(error_of([&] { c.required<int>("name"); }),
            "test.yaml: name: expected an integer, found \"zhoushan\"");
  EXPECT_EQ(error_of([&] { c.required<int>("absent"); }),
            "test.yaml: absent: missing required key (expected an integer)");
  EXPECT_EQ(error_of([&] { c.child("radar").required<bool>("radius_cells"); }),
            "test.yaml: radar.radius_cells: expected a boolean (true/false), found \"4\"");
  EXPECT_EQ(error_of([&] { c.elements("charts")[1].required<int>("file"); }),
            "test.yaml: charts[1].file: expected an integer, found \"b.yaml\"");
  EXPECT_EQ(error_of([&] { c.child("weights"); }),
            "test.yaml: weights: expected a mapping, found a list of 2 items");
  EXPECT_EQ(error_of([&] { c.elements("radar"); }),
            "test.yaml: radar: expected a list, found a mapping");
  EXPECT_EQ(error_of([&] { c.child("absent"); }),
            "test.yaml: absent: missing required section (expected a mapping)");
  EXPECT_EQ(error_of([&] { c.required<std::vector<int>>("cell_m"); }),
            "test.yaml: cell_m: expected a list of integers, found \"20.5\"");
}

TEST(ConfigNode, AllowOnlyRejectsAMisspeltKeyAndListsTheKnownOnes) {
  const auto c = ConfigNode::load_string("radar: {radius_cells: 4, radius_cels: 5}", "s.yaml");
  EXPECT_EQ(error_of([&] { c.child("radar").allow_only({"radius_cells", "noise"}); }),
            "s.yaml: radar.radius_cels: unknown key (known keys: radius_cells, noise)");
  EXPECT_EQ(error_of([&] { c.allow_only({"radar"}); }), "");
}

TEST(ConfigNode, AllowOnlyRejectsAScalarWhereAMappingBelongs) {
  const auto c = ConfigNode::load_string("radar: 4", "s.yaml");
  const ConfigNode radar(c.yaml()["radar"], c.file(), "radar");
  EXPECT_EQ(error_of([&] { radar.allow_only({"radius_cells"}); }),
            "s.yaml: radar: expected a mapping, found \"4\"");
}

TEST(ConfigNode, BadYamlAndMissingFilesNameTheFile) {
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open file (does it exist and is it readable?)");
  const auto dir = std::filesystem::temp_directory_path() /
                   ("usv_config_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto bad = dir / "bad.yaml";
  std::ofstream(bad) << "a: 1\nb: [1, 2\n";
  const std::string message = error_of([&] { ConfigNode::load_file(bad); });
  EXPECT_EQ(message.rfind(bad.string() + ": not valid YAML: ", 0), 0u) << message;
  EXPECT_NE(message.find(" at line "), std::string::npos) << message;
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: [", "--set"); }).rfind("--set: not valid YAML", 0), 0u);
  std::filesystem::remove_all(dir);
}

// YAML allows a list or a mapping as a key; keys() used to convert each with yaml-cpp, which
// threw its own exception (no file, no key) out of every allow_only().
TEST(ConfigNode, AKeyThatIsAListIsAConfigErrorNamingTheFile) {
  const auto node = ConfigNode::load_string("{[a, b]: 1, name: x}", "f.yaml");
  EXPECT_EQ(error_of([&] { node.allow_only({"name"}); }),
            "f.yaml: a key must be a plain name, found a list of 2 items");
  EXPECT_EQ(error_of([&] { node.keys(); }),
            "f.yaml: a key must be a plain name, found a list of 2 items");
}

// /dev/zero never ends: it is refused at the size limit instead of read forever.
TEST(ConfigNode, RefusesAnEndlessFileAtTheSizeLimit) {
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/dev/zero"); }),
            "/dev/zero: larger than the limit of 16777216 bytes for a YAML file");
}

TEST(ConfigNode, RefusesAYamlFileOverTheSizeLimit) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("usv_config_big_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(path);
    out << "a: 1\n";
  }
  std::filesystem::resize_file(path, (std::uintmax_t{16} << 20) + 1);  // sparse: no disk used
  EXPECT_EQ(error_of([&] { ConfigNode::load_file(path); }),
            path.string() + ": larger than the limit of 16777216 bytes for a YAML file");
  std::filesystem::remove(path);
}

TEST(ConfigNode, ResolvesRelativePathsAgainstTheFilesFolder) {
  const ConfigNode c(YAML::Load("chart: charts/a.yaml"), "/work/config/scenario.yaml", "");
  EXPECT_EQ(c.resolve_path("charts/a.yaml"), std::filesystem::path("/work/config/charts/a.yaml"));
  EXPECT_EQ(c.resolve_path("/abs/a.yaml"), std::filesystem::path("/abs/a.yaml"));
  const auto from_text = ConfigNode::load_string("x: 1", "");
  EXPECT_EQ(from_text.resolve_path("a.yaml"), std::filesystem::path("a.yaml"));
}

TEST(ConfigNode, AnErrorWithoutAFileSaysConfig) {
  const ConfigNode c(YAML::Load("n: x"), "", "");
  EXPECT_EQ(error_of([&] { c.required<int>("n"); }), "<config>: n: expected an integer, found \"x\"");
}

}  // namespace
}  // namespace usv::config
