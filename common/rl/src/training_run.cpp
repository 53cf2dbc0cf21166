#include "usv/rl/training_run.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "nn/model_file.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/rl/curve.hpp"
#include "usv/rl/learner.hpp"
#include "usv/rl/summary.hpp"

namespace usv::rl {

const char* const kPpoMetricsColumns =
    "update,global_step,actor_lr,critic_lr,policy_loss,value_loss,entropy,approx_kl,clip_frac,"
    "explained_var,actor_grad_norm,critic_grad_norm,rollout_s,update_s,steps_per_s";

namespace {

void check_writable_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("output directory '" + dir.string() + "' cannot be created: " +
                             (ec ? ec.message() : std::string("not a directory")));
  }
  const auto probe = dir / ".usv_train_write_test";
  {
    std::ofstream f(probe);
    if (!f || !(f << "x") || (f.close(), !f)) {
      throw std::runtime_error("output directory '" + dir.string() + "' is not writable");
    }
  }
  std::filesystem::remove(probe, ec);
}

std::ofstream open_out(const std::filesystem::path& p) {
  std::ofstream f(p);
  if (!f) throw std::runtime_error("cannot write '" + p.string() + "'");
  f << std::setprecision(9);
  return f;
}

}  // namespace

RunResult run_training(const TrainConfig& config, const RunOptions& options) {
  check_writable_dir(options.out_dir);
  const auto chart = chart_io::load_chart(config.scenario.chart_path);
  const auto grid = std::make_shared<const core::Grid>(chart.grid);
  const std::unique_ptr<Learner> learner = make_learner(config, grid);

  auto metrics = open_out(options.out_dir / "metrics.csv");
  auto episodes_csv = open_out(options.out_dir / "episodes.csv");
  episodes_csv << "end_step,env,return,length,outcome\n";

  std::vector<EpisodeStats> episodes;
  const auto t0 = std::chrono::steady_clock::now();
  double update_seconds = 0.0, rollout_seconds = 0.0;
  bool header_written = false;
  learner->train(
      [&](const MetricsRow& m) {
        if (!header_written) {
          metrics << "update,global_step";
          for (const auto& [name, value] : m.values) metrics << ',' << name;
          metrics << ",rollout_s,update_s,steps_per_s\n";
          header_written = true;
        }
        metrics << m.update << ',' << m.global_step;
        for (const auto& [name, value] : m.values) metrics << ',' << value;
        metrics << ',' << m.rollout_seconds << ',' << m.update_seconds << ',' << m.steps_per_second << "\n";
        update_seconds += m.update_seconds;
        rollout_seconds += m.rollout_seconds;
        if (options.on_progress) {
          const std::size_t n = std::min<std::size_t>(episodes.size(), 50);
          double ret = 0.0;
          int goals = 0;
          for (std::size_t i = episodes.size() - n; i < episodes.size(); ++i) {
            ret += episodes[i].episode_return;
            goals += episodes[i].outcome == core::Outcome::kGoal;
          }
          std::ostringstream s;
          s << std::fixed << std::setprecision(1) << "return " << (n ? ret / n : 0.0) << "  success "
            << std::setprecision(0) << (n ? 100.0 * goals / n : 0.0) << "%";
          options.on_progress(m.global_step, s.str());
        }
      },
      [&](const EpisodeStats& e) {
        episodes.push_back(e);
        episodes_csv << e.end_step << ',' << e.env << ',' << e.episode_return << ',' << e.length << ','
                     << core::outcome_name(e.outcome) << "\n";
      });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  metrics.close();
  episodes_csv.close();
  if (!metrics || !episodes_csv) throw std::runtime_error("writing the CSV files in '" + options.out_dir.string() + "' failed");

  const long long steps = learner->planned_steps();
  const auto cfg_json = to_json(config);
  RunResult result;
  result.model_path = options.out_dir / "model.safetensors";
  nn::save_networks(result.model_path.string(), learner->networks(),
                    {{"algorithm", config.algorithm},
                     {"policy_network", learner->policy_network()},
                     {"observation_spec", to_json(learner->spec()).dump()},
                     {"training_config", cfg_json.dump()},
                     {"seed", std::to_string(config.seed)}});

  // Final figures: the last `window` episodes.
  const std::size_t n = std::min<std::size_t>(episodes.size(), static_cast<std::size_t>(config.convergence.window));
  double ret = 0.0, len = 0.0;
  int goals = 0;
  for (std::size_t i = episodes.size() - n; i < episodes.size(); ++i) {
    ret += episodes[i].episode_return;
    len += episodes[i].length;
    goals += episodes[i].outcome == core::Outcome::kGoal;
  }
  nlohmann::json s;
  s["algorithm"] = config.algorithm;
  s["seed"] = config.seed;
  s["total_steps"] = steps;
  s["episodes"] = episodes.size();
  s["convergence_step"] = convergence_step(episodes, config.convergence.window, config.convergence.band);
  s["convergence_definition"] =
      "end step of the first episode after which the moving average of episode return (window " +
      std::to_string(config.convergence.window) + " episodes) stays within " +
      std::to_string(config.convergence.band) + " x (its max - min over the run) of its final value";
  s["final_window_episodes"] = n;
  s["final_mean_return"] = n ? ret / n : 0.0;
  s["final_mean_length"] = n ? len / n : 0.0;
  s["final_success_rate"] = n ? static_cast<double>(goals) / n : 0.0;
  s["wall_seconds"] = wall;
  s["steps_per_second"] = steps / std::max(1e-9, wall);
  s["rollout_steps_per_second"] = steps / std::max(1e-9, rollout_seconds);
  s["rollout_seconds"] = rollout_seconds;
  s["update_seconds"] = update_seconds;
  s["threads"] = config.threads;
  s["observation_spec"] = to_json(learner->spec());
  s["config"] = cfg_json;
  {
    auto f = open_out(options.out_dir / "summary.json");
    f << s.dump(2) << "\n";
  }
  std::vector<CurveSeries> series{{config.algorithm + " seed " + std::to_string(config.seed), {}, {}}};
  std::vector<double> returns;
  for (const auto& e : episodes) returns.push_back(e.episode_return);
  const auto ma = moving_average(returns, config.convergence.window);
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    series[0].steps.push_back(static_cast<double>(episodes[i].end_step));
    series[0].values.push_back(ma[i]);
  }
  draw_curve_png(series, options.out_dir / "curve.png",
                 "average reward (moving mean of " + std::to_string(config.convergence.window) + " episodes)");
  result.summary = s;
  return result;
}

}  // namespace usv::rl
