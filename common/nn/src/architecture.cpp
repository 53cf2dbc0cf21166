#include "usv/nn/architecture.hpp"

#include <set>
#include <stdexcept>

namespace usv::nn {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("architecture: \"" + key + "\" " + what);
}

Eigen::Index read_size(const nlohmann::json& json, const std::string& key, bool allow_zero) {
  const nlohmann::json& value = json.at(key);
  if (!value.is_number_integer()) fail(key, "must be an integer, got " + value.dump());
  const auto n = value.get<long long>();
  if (n < 0 || (n == 0 && !allow_zero)) fail(key, "must be positive, got " + value.dump());
  return static_cast<Eigen::Index>(n);
}

std::vector<Eigen::Index> read_sizes(const nlohmann::json& json, const std::string& key) {
  const nlohmann::json& value = json.at(key);
  if (!value.is_array()) fail(key, "must be an array of positive integers, got " + value.dump());
  std::vector<Eigen::Index> sizes;
  for (const auto& item : value) {
    if (!item.is_number_integer() || item.get<long long>() <= 0) {
      fail(key, "must be an array of positive integers, got " + value.dump());
    }
    sizes.push_back(static_cast<Eigen::Index>(item.get<long long>()));
  }
  return sizes;
}

}  // namespace

void Architecture::validate() const {
  // Every size at most 2^20, so that the products below (image size, layer shapes) stay far
  // inside Eigen::Index: a model file's architecture is input like any other.
  constexpr Eigen::Index kMaxSize = Eigen::Index{1} << 20;
  const std::string too_big = "must be at most " + std::to_string(kMaxSize);
  if (image && (image->channels > kMaxSize || image->height > kMaxSize || image->width > kMaxSize)) {
    fail("image", "dimensions " + too_big);
  }
  for (Eigen::Index c : conv_channels) {
    if (c > kMaxSize) fail("conv_channels", "entries " + too_big);
  }
  for (Eigen::Index h : hidden) {
    if (h > kMaxSize) fail("hidden", "entries " + too_big);
  }
  if (scalar_dim > kMaxSize) fail("scalar_dim", too_big);
  if (output_dim > kMaxSize) fail("output_dim", too_big);
  if (conv.kernel_size > kMaxSize) fail("conv_kernel", too_big);
  if (conv.stride > kMaxSize) fail("conv_stride", too_big);
  if (conv.padding > kMaxSize) fail("conv_padding", too_big);
  if (image && (image->channels <= 0 || image->height <= 0 || image->width <= 0)) {
    fail("image", "dimensions must be positive");
  }
  if (!image && !conv_channels.empty()) fail("conv_channels", "needs an \"image\"");
  for (Eigen::Index c : conv_channels) {
    if (c <= 0) fail("conv_channels", "entries must be positive");
  }
  for (Eigen::Index h : hidden) {
    if (h <= 0) fail("hidden", "entries must be positive");
  }
  if (scalar_dim < 0) fail("scalar_dim", "must not be negative");
  if (output_dim <= 0) fail("output_dim", "must be positive");
  if (observation_dim() == 0) fail("scalar_dim", "is 0 and there is no image: no input");
  if (conv.kernel_size <= 0) fail("conv_kernel", "must be positive");
  if (conv.stride <= 0) fail("conv_stride", "must be positive");
  if (conv.padding < 0) fail("conv_padding", "must not be negative");
  if (image) {
    ImageShape shape = *image;
    for (Eigen::Index c : conv_channels) {
      if (shape.height + 2 * conv.padding < conv.kernel_size ||
          shape.width + 2 * conv.padding < conv.kernel_size) {
        fail("conv_kernel", "is larger than the padded image in the conv stack");
      }
      shape = {c, (shape.height + 2 * conv.padding - conv.kernel_size) / conv.stride + 1,
               (shape.width + 2 * conv.padding - conv.kernel_size) / conv.stride + 1};
    }
  }
}

bool Architecture::operator==(const Architecture& other) const {
  return image == other.image && conv_channels == other.conv_channels &&
         conv.kernel_size == other.conv.kernel_size && conv.stride == other.conv.stride &&
         conv.padding == other.conv.padding && scalar_dim == other.scalar_dim &&
         hidden == other.hidden && activation == other.activation && output_dim == other.output_dim;
}

nlohmann::json to_json(const Architecture& architecture) {
  nlohmann::json json;
  json["image"] =
      architecture.image
          ? nlohmann::json::array({architecture.image->channels, architecture.image->height,
                                   architecture.image->width})
          : nlohmann::json(nullptr);
  json["conv_channels"] = architecture.conv_channels;
  json["conv_kernel"] = architecture.conv.kernel_size;
  json["conv_stride"] = architecture.conv.stride;
  json["conv_padding"] = architecture.conv.padding;
  json["scalar_dim"] = architecture.scalar_dim;
  json["hidden"] = architecture.hidden;
  json["activation"] = to_string(architecture.activation);
  json["output_dim"] = architecture.output_dim;
  return json;
}

Architecture architecture_from_json(const nlohmann::json& json) {
  if (!json.is_object()) throw std::invalid_argument("architecture: must be a JSON object");
  static const std::set<std::string> known = {"image",       "conv_channels", "conv_kernel",
                                              "conv_stride", "conv_padding",  "scalar_dim",
                                              "hidden",      "activation",    "output_dim"};
  for (const auto& item : json.items()) {
    if (!known.count(item.key())) fail(item.key(), "is not an architecture field");
  }
  Architecture a;
  if (json.contains("image") && !json.at("image").is_null()) {
    const nlohmann::json& image = json.at("image");
    if (!image.is_array() || image.size() != 3) {
      fail("image", "must be [C, H, W] or null, got " + image.dump());
    }
    const auto dims = read_sizes(json, "image");
    a.image = ImageShape{dims[0], dims[1], dims[2]};
  }
  if (json.contains("conv_channels")) a.conv_channels = read_sizes(json, "conv_channels");
  if (json.contains("conv_kernel")) a.conv.kernel_size = read_size(json, "conv_kernel", false);
  if (json.contains("conv_stride")) a.conv.stride = read_size(json, "conv_stride", false);
  if (json.contains("conv_padding")) a.conv.padding = read_size(json, "conv_padding", true);
  if (json.contains("scalar_dim")) a.scalar_dim = read_size(json, "scalar_dim", true);
  if (json.contains("hidden")) a.hidden = read_sizes(json, "hidden");
  if (json.contains("activation")) {
    const nlohmann::json& value = json.at("activation");
    if (!value.is_string()) fail("activation", "must be \"relu\" or \"tanh\", got " + value.dump());
    try {
      a.activation = activation_from_string(value.get<std::string>());
    } catch (const std::invalid_argument&) {
      fail("activation", "must be \"relu\" or \"tanh\", got " + value.dump());
    }
  }
  if (!json.contains("output_dim")) fail("output_dim", "is required");
  a.output_dim = read_size(json, "output_dim", false);
  a.validate();
  return a;
}

Architecture architecture_from_json_string(const std::string& text) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    // Not only parse_error: a number beyond a double's range (1e999) is out_of_range (406).
    throw std::invalid_argument(std::string("architecture: not valid JSON: ") + error.what());
  }
  return architecture_from_json(json);
}

}  // namespace usv::nn
