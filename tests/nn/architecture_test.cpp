#include "usv/nn/architecture.hpp"

#include <gtest/gtest.h>

namespace usv::nn {
namespace {

Architecture cnn_actor() {
  Architecture a;
  a.image = ImageShape{3, 11, 11};
  a.conv_channels = {16, 16};
  a.scalar_dim = 3;
  a.hidden = {64, 64};
  a.activation = Activation::relu;
  a.output_dim = 8;
  return a;
}

TEST(Architecture, RoundTripsThroughJson) {
  const Architecture a = cnn_actor();
  const nlohmann::json json = to_json(a);
  EXPECT_EQ(json.at("image"), nlohmann::json::parse("[3, 11, 11]"));
  EXPECT_EQ(json.at("activation"), "relu");
  EXPECT_EQ(architecture_from_json(json), a);
  EXPECT_EQ(architecture_from_json_string(json.dump()), a);
}

TEST(Architecture, ReadsTheDocumentedExampleWithDefaultsForOmittedKeys) {
  const Architecture a = architecture_from_json_string(
      R"({"image": null, "scalar_dim": 3, "hidden": [64, 64], "activation": "tanh",
          "output_dim": 1})");
  EXPECT_FALSE(a.image.has_value());
  EXPECT_TRUE(a.conv_channels.empty());
  EXPECT_EQ(a.conv.kernel_size, 3);
  EXPECT_EQ(a.conv.padding, 1);
  EXPECT_EQ(a.observation_dim(), 3);
}

TEST(Architecture, ObservationIsTheImageFollowedByTheScalars) {
  EXPECT_EQ(cnn_actor().image_size(), 363);
  EXPECT_EQ(cnn_actor().observation_dim(), 366);
}

void expect_rejected(const std::string& text, const std::string& key) {
  try {
    architecture_from_json_string(text);
    FAIL() << "accepted " << text;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(key), std::string::npos) << error.what();
  }
}

TEST(Architecture, RejectsBadFieldsNamingTheKey) {
  expect_rejected(R"({"scalar_dim": 3})", "output_dim");
  expect_rejected(R"({"scalar_dim": 3, "output_dim": 0})", "output_dim");
  expect_rejected(R"({"scalar_dim": 3, "output_dim": 2, "activation": "gelu"})", "activation");
  expect_rejected(R"({"scalar_dim": 3, "output_dim": 2, "hiden": [4]})", "hiden");
  expect_rejected(R"({"scalar_dim": 3, "output_dim": 2, "hidden": [4, -1]})", "hidden");
  expect_rejected(R"({"image": [3, 5], "output_dim": 2})", "image");
  expect_rejected(R"({"scalar_dim": 3, "conv_channels": [4], "output_dim": 2})", "conv_channels");
  expect_rejected(R"({"output_dim": 2})", "no input");
  expect_rejected(R"({"image": [1, 2, 2], "conv_channels": [4], "conv_padding": 0,
                      "output_dim": 2})",
                  "conv_kernel");
  expect_rejected("{not json", "not valid JSON");
}

// The model file's architecture is JSON too: a number beyond a double's range (out_of_range in
// nlohmann's parser, which fuzz_model_file found in the safetensors header) is invalid JSON.
TEST(Architecture, RejectsANumberBeyondADoublesRangeAsNotValidJson) {
  expect_rejected(R"({"scalar_dim": 3, "output_dim": 1e999})", "not valid JSON");
}

}  // namespace
}  // namespace usv::nn
