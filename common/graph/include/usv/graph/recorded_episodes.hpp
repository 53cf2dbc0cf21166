#pragma once
// The episodes of a recording (`usv bag record`), read back for pictures: every
// /usv/episode event reassembled into episode records as the logger does, and the
// radar radius the simulator used (from /usv/radar).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "usv/core/grid.hpp"
#include "usv/eval/episode_record.hpp"

namespace usv::graph {

struct RecordedEpisodes {
  std::vector<eval::EpisodeRecord> episodes;  // finished episodes, in the order they ended
  double radar_range_m = 0.0;                 // 0 when the recording holds no /usv/radar
  long long incomplete = 0;                   // episodes whose first recorded step was not 0
  long long step_gaps = 0;                    // missing or repeated steps
};

// Reads a recording folder or one .mcap file. Throws std::runtime_error naming the file
// for a file that cannot be read, a sample that does not decode, or a recording without
// a /usv/episode channel.
RecordedEpisodes read_recorded_episodes(const std::string& bag);

// What the planner believed and meant to do, from a recording of a planner run with
// --publish-belief: each /usv/belief and /usv/plan message is stamped with the /usv/state
// it answers, which puts it on (episode, step). A message whose stamp no recorded state
// has (a route published at an episode's start without --publish-belief) is left out.
struct RecordedPlannerViews {
  using Step = std::pair<int, int>;  // (episode, step)
  std::map<Step, core::Grid> beliefs;
  std::map<Step, std::vector<core::Cell>> routes;

  // The belief the planner held after `step` of `episode`: the newest published at or
  // before it (a belief is published when it changes, so this one may be an earlier
  // episode's). Null when none was.
  const core::Grid* belief_at(int episode, int step) const;
  // The route it meant to follow then: the newest of this episode at or before the step.
  // Null when none was.
  const std::vector<core::Cell>* route_at(int episode, int step) const;
};

// Reads the views of episodes up to `last_episode` from a recording folder or .mcap file;
// `chart` turns the route's poses (metres in the map frame) into cells. Throws
// std::runtime_error naming the file for a sample that does not decode, a belief whose
// size is not the chart's, or a route pose off the chart.
RecordedPlannerViews read_recorded_planner_views(const std::string& bag, const core::Grid& chart,
                                                 int last_episode);

}  // namespace usv::graph
