// Times the phases of one PPO iteration of a training config (default: Experiment 1,
// config/train/cnn_ppo_zhoushan.yaml), for the side-by-side comparison with
// pytorch_ppo_baseline.py (bench_vs_pytorch.sh runs both). Prints milliseconds per
// iteration (median over the iterations, and the minimum); asserts nothing.
//
//   rollout_forward  the rollout's network work alone: n_steps x (actor forward on the
//                    n_envs observations, categorical sample and log-prob, critic
//                    forward) + the last critic forward, as PpoLearner::rollout does
//                    it, on observations recorded from the real envs
//   env_step         VecEnv::step (episode step, auto-reset, observation encoding) for
//                    the same n_steps, with the actions the fresh actor sampled
//   trainer_rollout  PpoLearner's whole rollout (env + network + buffers + GAE)
//   trainer_update   PpoLearner's whole update (epochs x minibatches of forward,
//                    backward, clip, Adam; `threads` as in the config)
//
// The trainer figures are those of a real training run (rl::run_training, what
// `usv train` calls) of iterations + 1 updates, read from its metrics.csv.
//
// Usage: bench_ppo_phases [CONFIG] [--iterations N] [--threads T] [--dump DIR]
//   --dump DIR writes, for the PyTorch side, DIR/observations.f32 (batch x input_dim
//   float32, one observation after another), DIR/settings.json (shapes and PPO
//   settings), DIR/networks.safetensors (the actor and critic timed here) and their
//   outputs on those observations, DIR/actor_logits.f32 and DIR/critic_values.f32.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "usv/nn/distributions.hpp"
#include "usv/nn/heap.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/nn/network.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/rl/ppo.hpp"
#include "usv/rl/train_config.hpp"
#include "usv/rl/training_run.hpp"
#include "usv/rl/vec_env.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace usv;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void print_row(const char* name, const std::vector<double>& ms, const char* what) {
  std::printf("%-16s %10.3f %10.3f  %s\n", name, median(ms),
              *std::min_element(ms.begin(), ms.end()), what);
}

struct Options {
  std::filesystem::path config =
      std::filesystem::path(USV_SOURCE_DIR) / "config/train/cnn_ppo_zhoushan.yaml";
  int iterations = 20;
  int threads = 0;  // 0: the config's
  std::filesystem::path dump_dir;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--iterations") {
      o.iterations = std::stoi(value());
    } else if (a == "--threads") {
      o.threads = std::stoi(value());
    } else if (a == "--dump") {
      o.dump_dir = value();
    } else if (a == "--help" || a == "-h") {
      std::puts("bench_ppo_phases [CONFIG] [--iterations N] [--threads T] [--dump DIR]");
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option " + a);
    } else {
      o.config = a;
    }
  }
  if (o.iterations < 1) throw std::invalid_argument("--iterations must be at least 1");
  return o;
}

// Each update's rollout_s and update_s from a metrics.csv, in ms, without update 0.
void read_trainer_times(const std::filesystem::path& csv, std::vector<double>& rollout_ms,
                        std::vector<double>& update_ms) {
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty " + csv.string());
  auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream ss(text);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const auto header = split(line);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv.string() + ": no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t update = column("update"), rollout = column("rollout_s"),
                    update_s = column("update_s");
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.size() != header.size() || std::stoi(cells[update]) == 0) continue;
    rollout_ms.push_back(1e3 * std::stod(cells[rollout]));
    update_ms.push_back(1e3 * std::stod(cells[update_s]));
  }
  if (rollout_ms.empty()) throw std::runtime_error(csv.string() + ": no updates after the first");
}

// A matrix's floats in Eigen's column-major order (for observations: one after another).
void write_floats(const std::filesystem::path& path, const nn::Matrix& m) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(m.data()),
            static_cast<std::streamsize>(m.size() * sizeof(float)));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

nlohmann::json settings_json(const rl::TrainConfig& c, const rl::ObservationSpec& spec) {
  const auto& p = c.ppo;
  nlohmann::json j;
  j["config"] = c.file;
  j["image_side"] = spec.image_side();
  j["image_channels"] = spec.image_channels();
  j["conv_stride"] = c.network.conv_stride;
  j["scalar_dim"] = spec.scalar_dim();
  j["input_dim"] = spec.input_dim();
  j["conv_channels"] = c.network.conv_channels;
  j["hidden"] = c.network.hidden;
  j["activation"] = nn::to_string(c.network.activation);
  j["actions"] = core::kActionCount;
  j["threads"] = c.threads;
  j["total_steps"] = c.total_steps;
  j["n_envs"] = p.n_envs;
  j["n_steps"] = p.n_steps;
  j["epochs"] = p.epochs;
  j["minibatches"] = p.minibatches;
  j["gamma"] = p.gamma;
  j["gae_lambda"] = p.gae_lambda;
  j["clip"] = p.clip;
  j["entropy_coef"] = p.entropy_coef;
  j["value_coef"] = p.value_coef;
  j["max_grad_norm"] = p.max_grad_norm;
  j["actor_lr"] = p.actor_lr;
  j["critic_lr"] = p.critic_lr;
  j["adam_eps"] = 1e-5;  // PpoLearner's (CleanRL's)
  j["normalize_advantages"] = p.normalize_advantages;
  j["reward_scale"] = p.reward_scale;
  return j;
}

int run(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  rl::TrainConfig config = rl::load_train_config(opt.config);
  if (config.algorithm != "ppo") {
    throw std::invalid_argument(opt.config.string() + ": algorithm is '" + config.algorithm +
                                "'; this benchmark times PPO");
  }
  if (opt.threads > 0) config.threads = opt.threads;
  const auto& p = config.ppo;
  const auto chart = chart_io::load_chart(config.scenario.chart_path);
  const auto grid = std::make_shared<const core::Grid>(chart.grid);
  // The config's own observation (memory and route planes too), on its scenario's chart.
  const auto spec = rl::observation_spec_for(config, *grid);

  nn::Rng init_rng(1);
  nn::Network actor(rl::actor_architecture(config.network, spec), init_rng,
                    nn::InitOptions{std::sqrt(2.0), 0.01});
  nn::Network critic(rl::critic_architecture(config.network, spec), init_rng,
                     nn::InitOptions{std::sqrt(2.0), 1.0});
  std::printf("config %s\n", config.file.c_str());
  std::printf(
      "shapes input_dim=%d n_envs=%d n_steps=%d batch=%d minibatch=%d epochs=%d threads=%d\n",
      spec.input_dim(), p.n_envs, p.n_steps, p.batch(), p.minibatch_size(), p.epochs,
      config.threads);
  std::printf("params actor=%zu critic=%zu\n", actor.parameter_count(), critic.parameter_count());

  // One rollout's observations from the real envs, with the fresh actor's actions.
  rl::VecEnv envs(grid, config.scenario.episode, config.scenario.start_goal, spec, p.n_envs, 7);
  nn::Rng sample_rng(3);
  nn::Categorical dist;
  nn::Matrix recorded(spec.input_dim(), p.batch());
  std::vector<std::vector<int>> recorded_actions;
  for (int t = 0; t < p.n_steps; ++t) {
    recorded.middleCols(static_cast<Eigen::Index>(t) * p.n_envs, p.n_envs) = envs.observations();
    dist.set_logits(actor.forward(envs.observations()));
    recorded_actions.push_back(dist.sample(sample_rng));
    envs.step(recorded_actions.back());
    envs.finished().clear();
  }
  if (!opt.dump_dir.empty()) {
    std::filesystem::create_directories(opt.dump_dir);
    write_floats(opt.dump_dir / "observations.f32", recorded);
    std::ofstream(opt.dump_dir / "settings.json") << settings_json(config, spec).dump(2) << '\n';
    // The networks and their outputs on those observations, so the PyTorch side can
    // check that it computes the same functions.
    nn::save_networks((opt.dump_dir / "networks.safetensors").string(),
                      {{"actor", &actor}, {"critic", &critic}});
    write_floats(opt.dump_dir / "actor_logits.f32", actor.forward(recorded));
    write_floats(opt.dump_dir / "critic_values.f32", critic.forward(recorded));
  }

  std::vector<double> forward_ms, env_ms;
  nn::Matrix obs_buffer(spec.input_dim(), p.batch());
  std::vector<int> actions(static_cast<std::size_t>(p.batch()));
  std::vector<float> logp(actions.size()), values(actions.size());
  volatile float sink = 0;
  for (int it = 0; it < opt.iterations + 1; ++it) {  // +1: the first is a warm-up
    const auto t0 = Clock::now();
    for (int t = 0; t < p.n_steps; ++t) {
      const auto base = static_cast<std::size_t>(t) * static_cast<std::size_t>(p.n_envs);
      const auto step_obs = recorded.middleCols(static_cast<Eigen::Index>(base), p.n_envs);
      obs_buffer.middleCols(static_cast<Eigen::Index>(base), p.n_envs) = step_obs;
      dist.set_logits(actor.forward(step_obs));
      const std::vector<int> a = dist.sample(sample_rng);
      const nn::Vector lp = dist.log_prob(a);
      const nn::Matrix& v = critic.forward(step_obs);
      for (int e = 0; e < p.n_envs; ++e) {
        actions[base + e] = a[static_cast<std::size_t>(e)];
        logp[base + e] = lp[e];
        values[base + e] = v(0, e);
      }
    }
    sink = sink + critic.forward(recorded.rightCols(p.n_envs))(0, 0);
    const double forward = ms_since(t0);

    const auto t1 = Clock::now();
    for (int t = 0; t < p.n_steps; ++t) {
      envs.step(recorded_actions[static_cast<std::size_t>(t)]);
      obs_buffer.middleCols(static_cast<Eigen::Index>(t) * p.n_envs, p.n_envs) =
          envs.observations();
      envs.finished().clear();
    }
    const double env = ms_since(t1);
    if (it > 0) {
      forward_ms.push_back(forward);
      env_ms.push_back(env);
    }
  }

  // The real trainer (run_training, as `usv train` calls it), for iterations + 1 updates
  // (the first is a warm-up); its metrics.csv has each update's rollout_s and update_s.
  rl::TrainConfig run_config = config;
  run_config.total_steps = static_cast<long long>(opt.iterations + 1) * p.batch();
  const std::filesystem::path run_dir =
      std::filesystem::temp_directory_path() / ("bench_ppo_phases." + std::to_string(::getpid()));
  rl::RunOptions run_options;
  run_options.out_dir = run_dir;
  rl::run_training(run_config, run_options);
  std::vector<double> rollout_ms, update_ms;
  read_trainer_times(run_dir / "metrics.csv", rollout_ms, update_ms);
  std::filesystem::remove_all(run_dir);

  std::printf("%-16s %10s %10s  (ms per PPO iteration of %d env steps, %d iterations)\n", "phase",
              "median_ms", "min_ms", p.batch(), opt.iterations);
  print_row("rollout_forward", forward_ms, "network work of the rollout alone");
  print_row("env_step", env_ms, "VecEnv::step, encoding, auto-reset");
  print_row("trainer_rollout", rollout_ms, "PpoLearner rollout: env + network + GAE");
  print_row("trainer_update", update_ms, "PpoLearner update: epochs x minibatches, Adam");
  const double iteration = median(rollout_ms) + median(update_ms);
  std::printf("trainer_steps_per_s %.0f  (rollout alone %.0f)\n", p.batch() / (iteration / 1e3),
              p.batch() / (median(rollout_ms) / 1e3));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  usv::nn::keep_freed_buffers_in_heap();  // as `usv train` does
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bench_ppo_phases: " << e.what() << '\n';
    return 1;
  }
}
