#include "usv/nn/safetensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "file_support.hpp"

namespace usv::nn {
namespace {

TensorMap sample_tensors() {
  TensorMap tensors;
  tensors["b.weight"] = {
      {2, 3},
      {1.5f, -0.0f, 3.25f, std::numeric_limits<float>::infinity(),
       std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::quiet_NaN()}};
  tensors["a.bias"] = {{3}, {0.1f, 0.2f, 0.3f}};
  tensors["empty"] = {{0, 4}, {}};
  tensors["scalar"] = {{}, {42.0f}};
  return tensors;
}

TEST(Safetensors, RoundTripIsBitExactAndKeepsTheMetadata) {
  test::TempDir dir;
  const std::string path = dir.file("model.safetensors");
  const TensorMap tensors = sample_tensors();
  save_safetensors(path, tensors, {{"seed", "7"}, {"algorithm", R"({"name":"ppo"})"}});
  const SafetensorsFile file = load_safetensors(path);
  ASSERT_EQ(file.tensors.size(), tensors.size());
  for (const auto& [name, tensor] : tensors) {
    const TensorData& loaded = file.tensors.at(name);
    EXPECT_EQ(loaded.shape, tensor.shape) << name;
    ASSERT_EQ(loaded.values.size(), tensor.values.size()) << name;
    // memcmp of an empty tensor's null data is undefined (UBSan), so only non-empty ones.
    EXPECT_TRUE(tensor.values.empty() || std::memcmp(loaded.values.data(), tensor.values.data(),
                                                     tensor.values.size() * sizeof(float)) == 0)
        << name;
  }
  EXPECT_EQ(file.metadata.at("seed"), "7");
  EXPECT_EQ(file.metadata.at("algorithm"), R"({"name":"ppo"})");
  EXPECT_EQ(file.metadata.at("format"), "usv-planning-model");
  EXPECT_EQ(file.metadata.at("format_version"), "1");
}

TEST(Safetensors, WritesTheDocumentedLayoutWithAnAlignedDataSection) {
  test::TempDir dir;
  const std::string path = dir.file("layout.safetensors");
  save_safetensors(path, {{"w", {{2}, {1.0f, 2.0f}}}}, {});
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[i]);
  EXPECT_EQ(n % 8, 0u);
  ASSERT_EQ(bytes.size(), 8 + n + 8);
  const auto header = nlohmann::json::parse(bytes.substr(8, n));
  EXPECT_EQ(header.at("w").at("dtype"), "F32");
  EXPECT_EQ(header.at("w").at("data_offsets"), nlohmann::json::parse("[0, 8]"));
  EXPECT_EQ(bytes.substr(8 + n), test::float_bytes({1.0f, 2.0f}));
}

TEST(Safetensors, ReplacesAnExistingFileAndLeavesNoTemporaryBehind) {
  test::TempDir dir;
  const std::string path = dir.file("model.safetensors");
  save_safetensors(path, {{"w", {{1}, {1.0f}}}}, {});
  save_safetensors(path, {{"w", {{1}, {2.0f}}}}, {});
  EXPECT_EQ(load_safetensors(path).tensors.at("w").values[0], 2.0f);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Safetensors, APythonReaderUsingOnlyTheStandardLibraryParsesTheFile) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  test::TempDir dir;
  const std::string path = dir.file("model.safetensors");
  save_safetensors(path, sample_tensors(), {{"seed", "7"}});
  const std::string command = std::string("python3 ") + USV_NN_TEST_DIR + "/check_safetensors.py " +
                              path + " > " + dir.file("out.txt");
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(dir.file("out.txt"));
  const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(out.find("a.bias F32 [3] 0.1 0.2 0.3"), std::string::npos) << out;
  EXPECT_NE(out.find("scalar F32 [] 42.0"), std::string::npos) << out;
  EXPECT_NE(out.find("metadata seed 7"), std::string::npos) << out;
}

TEST(Safetensors, RefusesToSaveATensorWhoseValuesDoNotFillItsShape) {
  test::TempDir dir;
  EXPECT_THROW(save_safetensors(dir.file("x"), {{"w", {{2, 2}, {1, 2, 3}}}}, {}), ModelFileError);
}

TEST(Safetensors, RefusesToLetTheCallerOverrideTheFormatKeys) {
  test::TempDir dir;
  EXPECT_THROW(save_safetensors(dir.file("x"), {}, {{"format_version", "2"}}), ModelFileError);
}

TEST(Safetensors, ReportsAMissingFile) {
  test::TempDir dir;
  test::expect_load_error(dir.file("nowhere.safetensors"), "does not exist");
}

// A name over NAME_MAX (255 bytes) was reported as missing; a path through a file is missing.
TEST(Safetensors, ReportsAPathTheFileSystemRefusesWithItsReason) {
  test::TempDir dir;
  test::expect_load_error(dir.file(std::string(300, 'm') + ".safetensors"),
                          "cannot be looked up: File name too long");
  test::expect_load_error(dir.write("notes.txt", "not a folder").string() + "/m.safetensors",
                          "does not exist");
}

// /dev/zero would be read forever: only regular files are read.
TEST(Safetensors, RefusesAPathThatIsNotARegularFile) {
  test::expect_load_error("/dev/zero", "not a regular file");
}

TEST(Safetensors, ReportsAFileShorterThanTheLengthField) {
  test::TempDir dir;
  const std::string path = dir.file("short.safetensors");
  std::ofstream(path, std::ios::binary) << "abc";
  test::expect_load_error(path, "truncated");
}

TEST(Safetensors, ReportsAHeaderLengthLargerThanTheFile) {
  test::TempDir dir;
  const std::string path = dir.file("long_header.safetensors");
  test::write_raw(path, std::string("{") + test::kGoodMetadata + "}", "", 4096);
  test::expect_load_error(path, "truncated: header length 4096");
}

TEST(Safetensors, ReportsAHeaderThatIsNotJson) {
  test::TempDir dir;
  const std::string path = dir.file("garbage.safetensors");
  test::write_raw(path, "this is not json", "");
  test::expect_load_error(path, "not valid JSON");
}

// Found by fuzz_model_file: nlohmann's parser throws out_of_range, not parse_error, for a number
// beyond a double's range, and that escaped load_safetensors as no ModelFileError.
TEST(Safetensors, ReportsAHeaderNumberBeyondADoublesRangeAsNotValidJson) {
  test::TempDir dir;
  const std::string path = dir.file("overflow.safetensors");
  test::write_raw(path, R"({"__metadata__": {"format_version": 51e409557603043}})", "");
  test::expect_load_error(path, "not valid JSON");
}

TEST(Safetensors, ReportsAHeaderThatIsNotAnObject) {
  test::TempDir dir;
  const std::string path = dir.file("array.safetensors");
  test::write_raw(path, "[1, 2]", "");
  test::expect_load_error(path, "not a JSON object");
}

TEST(Safetensors, ReportsADtypeOtherThanF32) {
  test::TempDir dir;
  const std::string path = dir.file("f16.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "w": {"dtype": "F16", "shape": [2], "data_offsets": [0, 4]}})",
                  std::string(4, '\0'));
  test::expect_load_error(path, "dtype \"F16\"");
}

TEST(Safetensors, ReportsAShapeThatDisagreesWithTheByteCount) {
  test::TempDir dir;
  const std::string path = dir.file("shape.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "w": {"dtype": "F32", "shape": [3], "data_offsets": [0, 8]}})",
                  test::float_bytes({1, 2}));
  test::expect_load_error(path, "has shape [3] but data_offsets [0,8] span 8 bytes");
}

TEST(Safetensors, ReportsDataOffsetsPastTheEndOfTheFile) {
  test::TempDir dir;
  const std::string path = dir.file("cut.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "w": {"dtype": "F32", "shape": [4], "data_offsets": [0, 16]}})",
                  test::float_bytes({1, 2}));
  test::expect_load_error(path, "truncated: tensor 'w' data_offsets end at 16");
}

TEST(Safetensors, ReportsOverlappingTensors) {
  test::TempDir dir;
  const std::string path = dir.file("overlap.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "a": {"dtype": "F32", "shape": [2], "data_offsets": [0, 8]},
                           "b": {"dtype": "F32", "shape": [2], "data_offsets": [4, 12]}})",
                  test::float_bytes({1, 2, 3}));
  test::expect_load_error(path, "tensor 'b' data overlaps tensor 'a'");
}

TEST(Safetensors, ReportsOffsetsWhoseEndComesBeforeTheirBegin) {
  test::TempDir dir;
  const std::string path = dir.file("reversed.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "w": {"dtype": "F32", "shape": [1], "data_offsets": [4, 0]}})",
                  test::float_bytes({1}));
  test::expect_load_error(path, "out of order");
}

TEST(Safetensors, ReportsAGapBetweenTensors) {
  test::TempDir dir;
  const std::string path = dir.file("gap.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "w": {"dtype": "F32", "shape": [1], "data_offsets": [4, 8]}})",
                  test::float_bytes({1, 2}));
  test::expect_load_error(path, "gap in the data section before tensor 'w'");
}

TEST(Safetensors, ReportsTrailingBytesAfterTheLastTensor) {
  test::TempDir dir;
  const std::string path = dir.file("trailing.safetensors");
  test::write_raw(path,
                  std::string("{") + test::kGoodMetadata +
                      R"(, "w": {"dtype": "F32", "shape": [1], "data_offsets": [0, 4]}})",
                  test::float_bytes({1, 2}));
  test::expect_load_error(path, "4 trailing bytes");
}

TEST(Safetensors, ReportsAMetadataValueThatIsNotAString) {
  test::TempDir dir;
  const std::string path = dir.file("meta_number.safetensors");
  test::write_raw(path,
                  R"({"__metadata__": {"format": "usv-planning-model", "format_version": 1}})", "");
  test::expect_load_error(path, "metadata value of 'format_version' is not a string");
}

TEST(Safetensors, ReportsAMissingMetadataSection) {
  test::TempDir dir;
  const std::string path = dir.file("no_meta.safetensors");
  test::write_raw(path, R"({"w": {"dtype": "F32", "shape": [1], "data_offsets": [0, 4]}})",
                  test::float_bytes({1}));
  test::expect_load_error(path, "no \"__metadata__\"");
}

TEST(Safetensors, ReportsAMissingFormatVersionKey) {
  test::TempDir dir;
  const std::string path = dir.file("no_version.safetensors");
  test::write_raw(path, R"({"__metadata__": {"format": "usv-planning-model"}})", "");
  test::expect_load_error(path, "metadata key 'format_version' is missing");
}

TEST(Safetensors, ReportsAFileOfAnotherFormat) {
  test::TempDir dir;
  const std::string path = dir.file("other.safetensors");
  test::write_raw(path, R"({"__metadata__": {"format": "pt", "format_version": "1"}})", "");
  test::expect_load_error(path, "metadata format is 'pt'");
}

TEST(Safetensors, ReportsAnUnsupportedFormatVersion) {
  test::TempDir dir;
  const std::string path = dir.file("v2.safetensors");
  test::write_raw(
      path, R"({"__metadata__": {"format": "usv-planning-model", "format_version": "2"}})", "");
  test::expect_load_error(path, "unsupported format_version '2'");
}

TEST(Safetensors, ReportsATensorEntryWithoutItsFields) {
  test::TempDir dir;
  const std::string path = dir.file("fields.safetensors");
  test::write_raw(path, std::string("{") + test::kGoodMetadata + R"(, "w": {"dtype": "F32"}})", "");
  test::expect_load_error(path, "tensor 'w' needs");
}

}  // namespace
}  // namespace usv::nn
