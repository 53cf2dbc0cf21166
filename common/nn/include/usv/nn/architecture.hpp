#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "usv/nn/activations.hpp"
#include "usv/nn/conv2d.hpp"

namespace usv::nn {

// What NetworkT builds: image → conv stack → flatten → concat with scalar features →
// MLP → linear output head. Serialised as JSON (README.md, "Architecture JSON"):
//   {"image": [C, H, W] or null, "conv_channels": [16, 16], "conv_kernel": 3,
//    "conv_stride": 1, "conv_padding": 1, "scalar_dim": 3, "hidden": [64, 64],
//    "activation": "tanh", "output_dim": 8}
// The observation a network takes is one column of image_size() + scalar_dim values:
// the C×H×W image (channel-major) first, then the scalars.
struct Architecture {
  std::optional<ImageShape> image;           // no image input (and no conv stack) if empty
  std::vector<Eigen::Index> conv_channels;   // output channels of each conv layer
  Conv2dOptions conv;                        // shared by every conv layer
  Eigen::Index scalar_dim = 0;               // scalar features appended after the image
  std::vector<Eigen::Index> hidden;          // widths of the hidden MLP layers
  Activation activation = Activation::tanh;  // after every conv and hidden layer
  Eigen::Index output_dim = 1;               // logits for an actor, 1 for a critic

  Eigen::Index image_size() const { return image ? image->size() : 0; }
  Eigen::Index observation_dim() const { return image_size() + scalar_dim; }

  // Throws std::invalid_argument naming the field and value when it cannot be built.
  void validate() const;

  bool operator==(const Architecture& other) const;
  bool operator!=(const Architecture& other) const { return !(*this == other); }
};

nlohmann::json to_json(const Architecture& architecture);
// Missing optional keys take the defaults above; "output_dim" is required and unknown
// keys are rejected (a typo should not silently change the network). Throws
// std::invalid_argument naming the key. Validates the result.
Architecture architecture_from_json(const nlohmann::json& json);
Architecture architecture_from_json_string(const std::string& text);

}  // namespace usv::nn
