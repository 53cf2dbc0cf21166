#include "usv/nn/model_file.hpp"

#include <set>

namespace usv::nn {

namespace {

std::string architecture_key(const std::string& name) { return name + ".architecture"; }

void check_name(const std::string& path, const std::string& name) {
  if (name.empty() || name.find('.') != std::string::npos) {
    throw ModelFileError(path, "invalid network name '" + name + "' (non-empty, no '.')");
  }
}

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

Architecture stored_architecture(const SafetensorsFile& file, const std::string& name) {
  check_name(file.path, name);
  const auto found = file.metadata.find(architecture_key(name));
  if (found == file.metadata.end()) {
    throw ModelFileError(file.path, "metadata key '" + architecture_key(name) +
                                        "' is missing (no network named '" + name + "')");
  }
  try {
    return architecture_from_json_string(found->second);
  } catch (const std::invalid_argument& error) {
    throw ModelFileError(file.path, "metadata '" + architecture_key(name) + "': " + error.what());
  }
}

// How many parameters a network of this (validated) architecture has, in long double: with
// every size up to 2^20 a conv layer's count can pass 2^64.
long double parameter_count(const Architecture& a) {
  long double count = 0;
  long double features = static_cast<long double>(a.scalar_dim);
  if (a.image) {
    ImageShape shape = *a.image;
    for (Eigen::Index c : a.conv_channels) {
      count += static_cast<long double>(c) * shape.channels * a.conv.kernel_size *
                   a.conv.kernel_size + c;
      shape = {c, (shape.height + 2 * a.conv.padding - a.conv.kernel_size) / a.conv.stride + 1,
               (shape.width + 2 * a.conv.padding - a.conv.kernel_size) / a.conv.stride + 1};
    }
    features += static_cast<long double>(shape.channels) * shape.height * shape.width;
  }
  long double in = features;
  for (Eigen::Index h : a.hidden) {
    count += in * h + h;
    in = static_cast<long double>(h);
  }
  return count + in * a.output_dim + a.output_dim;
}

}  // namespace

void save_networks(const std::string& path, const std::vector<NamedNetwork>& networks,
                   const Metadata& metadata) {
  TensorMap tensors;
  Metadata all = metadata;
  nlohmann::json names = nlohmann::json::array();
  std::set<std::string> seen;
  auto reserve = [&](const std::string& key, std::string value) {
    if (metadata.count(key)) {
      throw ModelFileError(path, "metadata key '" + key + "' is reserved for the network files");
    }
    all[key] = std::move(value);
  };
  for (const auto& [name, network] : networks) {
    check_name(path, name);
    if (!network) throw ModelFileError(path, "network '" + name + "' is null");
    if (!seen.insert(name).second) throw ModelFileError(path, "network '" + name + "' given twice");
    names.push_back(name);
    reserve(architecture_key(name), to_json(network->architecture()).dump());
    for (const auto& p : network->parameters()) {
      TensorData& tensor = tensors[name + "." + p.name];
      tensor.shape = p.shape;
      tensor.values.assign(p.value->data(), p.value->data() + p.value->size());
    }
  }
  reserve("networks", names.dump());
  save_safetensors(path, tensors, all);
}

void save_network(const std::string& path, const std::string& name, const Network& network,
                  const Metadata& metadata) {
  save_networks(path, {{name, &network}}, metadata);
}

std::vector<std::string> network_names(const SafetensorsFile& file) {
  const auto found = file.metadata.find("networks");
  if (found == file.metadata.end()) {
    throw ModelFileError(file.path, "metadata key 'networks' is missing");
  }
  try {
    const nlohmann::json names = nlohmann::json::parse(found->second);
    return names.get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& error) {
    throw ModelFileError(file.path, std::string("metadata 'networks' is not a JSON array of "
                                                "strings: ") +
                                        error.what());
  }
}

void load_parameters(const SafetensorsFile& file, const std::string& name, Network& network) {
  const Architecture stored = stored_architecture(file, name);
  if (stored != network.architecture()) {
    throw ModelFileError(file.path, "network '" + name + "' was stored with architecture " +
                                        to_json(stored).dump() + ", not " +
                                        to_json(network.architecture()).dump());
  }
  std::set<std::string> expected;
  for (const auto& p : network.parameters()) {
    const std::string key = name + "." + p.name;
    expected.insert(key);
    const auto found = file.tensors.find(key);
    if (found == file.tensors.end()) {
      throw ModelFileError(file.path, "tensor '" + key + "' is missing");
    }
    if (found->second.shape != p.shape) {
      throw ModelFileError(file.path, "tensor '" + key + "' has shape " +
                                          shape_text(found->second.shape) +
                                          ", the architecture needs " + shape_text(p.shape));
    }
    std::copy(found->second.values.begin(), found->second.values.end(), p.value->data());
  }
  const std::string prefix = name + ".";
  for (const auto& [key, tensor] : file.tensors) {
    if (key.compare(0, prefix.size(), prefix) == 0 && !expected.count(key)) {
      throw ModelFileError(file.path,
                           "tensor '" + key + "' is not a parameter of network '" + name + "'");
    }
  }
}

Network load_network(const SafetensorsFile& file, const std::string& name) {
  const Architecture architecture = stored_architecture(file, name);
  // The network is allocated before its tensors are checked one by one, so an architecture
  // that asks for far more parameters than the file holds values (a small file claiming
  // hidden: [1000000]) is refused first: loading never allocates more than the file's values
  // plus 2^20 parameters (4 MB). Within that slack the per-tensor errors below name what is
  // missing.
  std::uint64_t held = 0;
  const std::string prefix = name + ".";
  for (const auto& [key, tensor] : file.tensors) {
    if (key.compare(0, prefix.size(), prefix) == 0) held += tensor.values.size();
  }
  const long double needed = parameter_count(architecture);
  if (needed > static_cast<long double>(held) + (1 << 20)) {
    throw ModelFileError(file.path, "network '" + name + "': its architecture has " +
                                        std::to_string(static_cast<double>(needed)) +
                                        " parameters, the file holds " + std::to_string(held) +
                                        " values for it");
  }
  Network network(architecture);
  load_parameters(file, name, network);
  return network;
}

Network load_network(const std::string& path, const std::string& name) {
  return load_network(load_safetensors(path), name);
}

}  // namespace usv::nn
