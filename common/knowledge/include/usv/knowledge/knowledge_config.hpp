#pragma once
// The `knowledge:` block of a scenario (or any file that embeds it):
//
//   knowledge:
//     mode: partial            # known (default) | partial | unknown
//     seed: 1                  # seeds the perturbations (default 1)
//     phantom_land: 4          # partial only, each 0 (off) by default:
//     phantom_radius_cells: 2  #   every key of knowledge::Perturbations, same name,
//     uncharted_islands: 3     #   meaning and order as in knowledge.hpp
//     max_island_cells: 60
//     uncharted_rocks: 10
//     rock_max_cells: 3
//     coastline_shift_cells: 1
//     unknown_regions: 2
//     unknown_radius_cells: 8
//
// A perturbation key given outside mode: partial is an error, as is an unknown key, an
// unknown mode, or a value out of range; every error names the file, key and value.
#include "usv/config/config_node.hpp"
#include "usv/knowledge/knowledge.hpp"

namespace usv::knowledge {

// The keys read_knowledge_config() understands: mode, seed, then perturbation_keys().
std::vector<std::string> knowledge_keys();

// Throws config::ConfigError.
KnowledgeConfig read_knowledge_config(const config::ConfigNode& node);

}  // namespace usv::knowledge
