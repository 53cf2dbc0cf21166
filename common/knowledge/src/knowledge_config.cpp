#include "usv/knowledge/knowledge_config.hpp"

namespace usv::knowledge {

std::vector<std::string> knowledge_keys() {
  std::vector<std::string> keys{"mode", "seed"};
  for (auto& k : perturbation_keys()) keys.push_back(std::move(k));
  return keys;
}

KnowledgeConfig read_knowledge_config(const config::ConfigNode& node) {
  node.allow_only(knowledge_keys());
  KnowledgeConfig k;
  const auto mode = node.optional<std::string>("mode", to_string(k.mode));
  try {
    k.mode = parse_knowledge_mode(mode);
  } catch (const KnowledgeError& e) {
    node.fail(e.key(), e.message());
  }
  const auto seed = node.optional<long long>("seed", static_cast<long long>(k.seed));
  if (seed < 0) node.fail("seed", "must be a non-negative integer, got " + std::to_string(seed));
  k.seed = static_cast<std::uint64_t>(seed);

  Perturbations& p = k.perturbations;
  const std::pair<const char*, int*> fields[] = {
      {"phantom_land", &p.phantom_land},
      {"phantom_radius_cells", &p.phantom_radius_cells},
      {"uncharted_islands", &p.uncharted_islands},
      {"max_island_cells", &p.max_island_cells},
      {"uncharted_rocks", &p.uncharted_rocks},
      {"rock_max_cells", &p.rock_max_cells},
      {"coastline_shift_cells", &p.coastline_shift_cells},
      {"unknown_regions", &p.unknown_regions},
      {"unknown_radius_cells", &p.unknown_radius_cells}};
  for (const auto& [key, field] : fields) {
    if (!node.has(key)) continue;
    if (k.mode != KnowledgeMode::kPartial) {
      node.fail(key,
                std::string("is a perturbation setting, used only with mode: partial (mode is ") +
                    to_string(k.mode) + ")");
    }
    *field = node.required<int>(key);
  }
  try {
    validate(k);
  } catch (const KnowledgeError& e) {
    node.fail(e.key(), e.message());
  }
  return k;
}

}  // namespace usv::knowledge
