// Environment core speed: steps per second of core::Episode with the radar image
// extracted every step, on the Zhoushan chart, against a bare move-only loop run in
// the same process as the baseline. Prints figures; asserts nothing.
#include <chrono>
#include <cstdio>

#include "usv/chart_io/chart_loader.hpp"
#include "usv/core/episode.hpp"
#include "usv/core/rng.hpp"
#include "usv/scenario/episode_source.hpp"

using namespace usv;

namespace {
template <class F>
double rate(long steps, F&& body) {
  const auto t0 = std::chrono::steady_clock::now();
  body();
  return steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000000;
  const auto chart = chart_io::load_chart(std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml");
  const auto grid = std::make_shared<const core::Grid>(chart.grid);
  for (double range : {153.0, 510.0}) {
    core::EpisodeConfig cfg;
    cfg.radar.range_m = range;
    const scenario::EpisodeSource source(*grid, cfg, {}, 1);
    core::Episode env(grid, cfg);
    core::Rng rng(7);
    int episode = 0;
    long checksum = 0;
    const double full = rate(steps, [&] {
      env.reset(source.episode(episode).start, source.episode(episode).goal);
      for (long i = 0; i < steps; ++i) {
        const auto r = env.step(static_cast<core::Action>(rng.uniform_int(8)));
        checksum += env.observation().radar.cells[0];
        if (r.done()) {
          ++episode;
          env.reset(source.episode(episode % 64).start, source.episode(episode % 64).goal);
        }
      }
    });
    // Baseline: only the move rule, no radar, reward or bookkeeping.
    core::Cell c = source.episode(0).start;
    const double bare = rate(steps, [&] {
      for (long i = 0; i < steps; ++i) {
        const auto m = core::attempt_move(*grid, c, static_cast<core::Action>(rng.uniform_int(8)), {});
        if (m.outcome == core::MoveOutcome::kMoved) c = m.target;
        checksum += c.x;
      }
    });
    std::printf("radar %.0f m (%dx%d image): %.2f M steps/s with radar+reward, %.2f M moves/s bare, ratio %.2f"
                " (checksum %ld)\n",
                range, env.observation().radar.side(), env.observation().radar.side(), full / 1e6, bare / 1e6,
                full / bare, checksum);
  }
  return 0;
}
