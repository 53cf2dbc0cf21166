#pragma once

#include <string>
#include <utility>
#include <vector>

#include "usv/nn/network.hpp"
#include "usv/nn/safetensors.hpp"

namespace usv::nn {

// Whole networks in one safetensors file (README.md, "Model file"). Each network has a
// name (non-empty, no '.'), e.g. "actor" and "critic"; its parameters are stored as
// "<name>.<parameter name>" ("actor.conv.0.weight") and its architecture as JSON in the
// metadata key "<name>.architecture". The metadata key "networks" lists the names as a
// JSON array. Other metadata (observation spec, algorithm, training config, seed) is the
// caller's, as strings.

using NamedNetwork = std::pair<std::string, const Network*>;

// Throws ModelFileError on a bad name, a caller key that collides with the keys above,
// or a write failure.
void save_networks(const std::string& path, const std::vector<NamedNetwork>& networks,
                   const Metadata& metadata = {});
void save_network(const std::string& path, const std::string& name, const Network& network,
                  const Metadata& metadata = {});

// The names listed in the "networks" metadata key.
std::vector<std::string> network_names(const SafetensorsFile& file);

// Rebuilds network `name` from its stored architecture and loads its parameters. Throws
// ModelFileError (naming the file) if the architecture is missing or invalid, or a
// tensor is missing, unexpected, or of the wrong shape.
Network load_network(const SafetensorsFile& file, const std::string& name);
Network load_network(const std::string& path, const std::string& name);

// Loads parameters into an existing network (e.g. to resume training); the stored
// architecture must equal network.architecture().
void load_parameters(const SafetensorsFile& file, const std::string& name, Network& network);

}  // namespace usv::nn
