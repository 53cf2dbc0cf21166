#pragma once
// Draws what the planner knows against the truth (knowledge::make_world), for a person
// to look at: each cell coloured by knowledge::classify(), with a legend of the colours
// and their cell counts under the chart.
#include <filesystem>
#include <string>

#include "usv/core/grid.hpp"

namespace usv::pictures {

struct KnowledgePngOptions {
  int pixels_per_cell = 0;  // 0: chosen so that the chart is about 900 pixels wide
  std::string title;
};

// Writes a PNG. Throws std::invalid_argument when the grids differ in size and
// std::runtime_error naming the path if it cannot be written.
void write_knowledge_png(const core::Grid& truth, const core::Grid& believed,
                         const std::filesystem::path& path,
                         const KnowledgePngOptions& options = {});

}  // namespace usv::pictures
