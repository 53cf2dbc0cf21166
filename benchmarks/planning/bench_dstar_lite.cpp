// D* Lite's repair against replanning from scratch, per step of real episodes: the radar's
// scans feed the belief map, D* Lite repairs its route, and A* is searched again on the
// same belief (unknown free, the believed chart's land a wall) in the same process as the
// baseline. Then D* Lite learning the chart's trust, chart-wide and per landmass, with the
// repricing before the move and after it (RouteCosts::defer_repricing: the decision, and the
// work after the move).
// Prints mean and p99 per step and the ratios to A*; asserts nothing.
//   bench_dstar_lite [SCENARIO.yaml] [EPISODES]   (default: the held-out kornati_partial.yaml, 100)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "usv/chart_io/chart_loader.hpp"
#include "usv/core/episode.hpp"
#include "usv/core/percentile.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/grid_search.hpp"
#include "usv/scenario/episode_source.hpp"
#include "usv/scenario/scenario.hpp"

using namespace usv;
using Clock = std::chrono::steady_clock;

namespace {
double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

struct Times {
  std::vector<double> decision, after;
  double mean() const {
    double sum = 0.0;
    for (double t : decision) sum += t;
    return decision.empty() ? 0.0 : sum / static_cast<double>(decision.size());
  }
};

// Runs `planner` over the scenario's episodes; with `replan`, also times A* from the USV's
// cell on each step's belief (the grid is made outside the timing: only the search counts).
Times run(const knowledge::World& world, const scenario::Scenario& scn, int episodes,
          planning::DStarLitePlanner& planner, Times* replan = nullptr) {
  const scenario::EpisodeSource source(*world.truth, scn.episode, scn.start_goal, scn.seed);
  core::Episode env(world.truth, scn.episode);
  planner.set_environment(world.believed, scn.episode);
  Times times;
  for (int i = 0; i < episodes; ++i) {
    const auto pair = source.episode(i);
    env.reset(pair.start, pair.goal);
    planner.begin_episode(pair.start, pair.goal);
    while (!env.done()) {
      auto t0 = Clock::now();
      const core::Action a = planner.next_action(env.observation());
      times.decision.push_back(us_since(t0));
      t0 = Clock::now();
      planner.after_action();
      times.after.push_back(us_since(t0));
      if (replan) {
        core::Grid belief = planner.belief().optimistic_grid();
        auto occupancy = belief.occupancy();
        occupancy[static_cast<std::size_t>(belief.index(pair.goal))] = core::kFree;
        belief = core::Grid(belief.width(), belief.height(), belief.resolution(), occupancy);
        t0 = Clock::now();
        const auto found =
            planning::shortest_path(belief, scn.episode.motion, env.position(), pair.goal, 1.0);
        replan->decision.push_back(us_since(t0));
        (void)found;  // none on this belief is a search too
      }
      env.step(a);
    }
  }
  return times;
}

void row(const char* name, Times t, double baseline_mean) {  // a copy: percentile sorts
  std::printf("%-44s %8zu %9.2f %9.2f %9.2f %8.2f\n", name, t.decision.size(), t.mean(),
              core::percentile(t.decision, 0.99),
              t.after.empty() ? 0.0 : core::percentile(t.after, 0.99),
              baseline_mean / std::max(t.mean(), 1e-9));
}
}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(USV_SOURCE_DIR) + "/config/scenarios/kornati_partial.yaml";
  const int episodes = argc > 2 ? std::atoi(argv[2]) : 100;
  try {
    const auto scn = scenario::load_scenario(path);
    const auto chart = chart_io::load_chart(scn.chart_path);
    const auto world =
        knowledge::make_world(std::make_shared<const core::Grid>(chart.grid), scn.knowledge);
    std::printf("%s, %s mode, %d episodes\n", chart.name.c_str(),
                knowledge::to_string(scn.knowledge.mode), episodes);
    std::printf("%-44s %8s %9s %9s %9s %8s\n", "per step", "steps", "mean_us", "p99_us",
                "after_p99", "A*/this");
    planning::DStarLitePlanner plain;
    Times replanned;
    const Times dstar = run(world, scn, episodes, plain, &replanned);
    planning::RouteCosts learned{32.0, 8.0};
    planning::DStarLitePlanner exact(learned);
    learned.defer_repricing = true;
    planning::DStarLitePlanner deferred(learned);
    // As config/planners/dstar_lite_learned_chart.yaml since Dec 24: per landmass too.
    planning::RouteCosts per_landmass{32.0, 8.0};
    per_landmass.landmass_prior_cells = 2.0;
    planning::DStarLitePlanner landmass_exact(per_landmass);
    per_landmass.defer_repricing = true;
    planning::DStarLitePlanner landmass_deferred(per_landmass);
    const double base = replanned.mean();
    row("A* searched again on the belief", replanned, base);
    row("D* Lite, repaired", dstar, base);
    row("D* Lite learning the trust, repriced before", run(world, scn, episodes, exact), base);
    row("the same, repriced after the move", run(world, scn, episodes, deferred), base);
    row("learning it per landmass, repriced before", run(world, scn, episodes, landmass_exact),
        base);
    row("the same, repriced after the move", run(world, scn, episodes, landmass_deferred), base);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dstar_lite: %s\n", e.what());
    return 1;
  }
  return 0;
}
