// usv train: trains a learner from a training config and writes the model, metrics,
// curve and summary (layout: common/rl/include/usv/rl/training_run.hpp).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "commands.hpp"
#include "usv/cli/args.hpp"
#include "usv/cli/progress.hpp"
#include "usv/config/param_table.hpp"
#include "usv/nn/heap.hpp"
#include "usv/parallel/data_parallel.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::tools {

namespace {

// A data-parallel rank other than 0 trains beside rank 0 (its envs, the same averaged
// steps) and keeps quiet: its files go to a scratch folder that is removed afterwards.
// Resuming, it gets rank 0's checkpoint from rank 0 (run_training), so its host need not
// hold the run folder.
int run_train_follower(const rl::TrainConfig& config, const parallel::World& world, bool resume) {
  // The error_code overload: a TMPDIR that is no folder would otherwise escape as a bare
  // filesystem_error from this rank, naming neither the variable nor the rank.
  std::error_code ec;
  const auto tmp = std::filesystem::temp_directory_path(ec);
  if (ec) {
    const char* env = std::getenv("TMPDIR");
    throw std::runtime_error("data-parallel rank " + std::to_string(world.rank()) +
                             ": no folder for its scratch files: TMPDIR=" + (env ? env : "") + ": " + ec.message());
  }
  rl::RunOptions options;
  options.out_dir = tmp / ("usv-train-rank" + std::to_string(world.rank()) + "-" +
                           std::to_string(static_cast<long long>(::getpid())));
  options.resume = resume;
  try {
    rl::run_training(config, options);
  } catch (...) {
    std::filesystem::remove_all(options.out_dir, ec);
    throw;
  }
  std::filesystem::remove_all(options.out_dir, ec);
  return 0;
}

// On a data-parallel run an error on one rank ends every rank, after saying what it was:
// the others would otherwise wait for it in their next all-reduce, for ever.
template <class Body>
int on_every_rank_or_none(const parallel::World& world, Body&& body) {
  if (!world.parallel()) return body();
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << "usv train: error: " << e.what() << " (" << world.describe() << "; ending every rank)" << std::endl;
    world.abort_all(1);
  }
}

// Rank 0 (or the only process): trains with the progress bar and writes the run.
int run_train_leader(const cli::ArgParser& args, const rl::TrainConfig& config, const parallel::World& world) {
  const long long batch = config.ppo.batch() * world.size();
  const long long steps = (config.total_steps + batch - 1) / batch * batch;
  std::cout << "training " << config.algorithm << " (" << rl::to_string(config.observation_mode)
            << (config.sensing ? ", radar image" : ", no sensing") << ") for " << steps
            << " steps, seed " << config.seed << ", "
            << (config.algorithm == "ppo" && !world.parallel() ? config.threads : 1) << " thread(s)"
            << (world.parallel() ? ", " + std::to_string(world.size()) + " ranks" : "") << " -> "
            << args.get_optional("--resume").value_or(args.get("--out")) << std::endl;

  cli::ProgressBar progress(steps, "steps");
  rl::RunOptions options;
  options.out_dir = args.get("--out");
  if (args.has("--checkpoint-every"))
    options.checkpoint_every = args.get_int_at_least("--checkpoint-every", 1);
  if (auto dir = args.get_optional("--resume")) {
    if (args.get("--out") != "runs/train" && args.get("--out") != *dir)
      args.fail("--resume DIR continues the run in DIR: leave out --out or give the same folder");
    options.out_dir = *dir;
    options.resume = true;
  }
  options.on_warning = [](const std::string& warning) {
    std::cerr << "[WARN] " << warning << std::endl;
  };
  std::string last_status;
  options.on_progress = [&](long long done, const std::string& status) {
    last_status = status;
    progress.update(done, status);
  };
  const rl::RunResult result = rl::run_training(config, options);
  progress.finish(last_status);
  const auto& s = result.summary;
  std::cout << "final mean return " << s["final_mean_return"].get<double>() << ", success rate "
            << s["final_success_rate"].get<double>() << " (last "
            << s["final_window_episodes"].get<std::size_t>() << " episodes), convergence step "
            << s["convergence_step"].get<long long>() << "\n"
            << "wall " << s["wall_seconds"].get<double>() << " s, "
            << s["steps_per_second"].get<double>() << " steps/s (rollout alone "
            << s["rollout_steps_per_second"].get<double>() << " steps/s)\n"
            << "wrote " << result.model_path.string()
            << ", metrics.csv, episodes.csv, curve.png, summary.json\n";
  return 0;
}

}  // namespace

int run_train(const Args& argv) {
  cli::ArgParser args(
      "usv train",
      "Trains a learner (CNN-PPO, PPO, DQN, SAC) and writes model, metrics, curve and summary.");
  args.option("--config", "FILE.yaml", "training config (config/train/*.yaml)");
  args.option("--experiment", "FILE.yaml",
              "instead: several configs over several seeds (config/experiments/exp*.yaml)");
  args.option("--seed", "S", "seed (default: the config's)");
  args.option("--steps", "N", "total env steps (default: the config's)");
  args.option("--threads", "T", "1 or 2 (default: the config's)");
  args.option("--out", "DIR", "output directory", "runs/train");
  args.option("--checkpoint-every", "N",
              "PPO: write DIR/checkpoint.safetensors every N env steps and at the end");
  args.option(
      "--resume", "DIR",
      "PPO: continue the run in DIR from its checkpoint (same --config; --steps may grow it)");
  args.option("--init-from", "MODEL",
              "PPO: start from this model's networks (the config's init_from)");
  args.option(
      "--redraw-curve", "DIR",
      "draw DIR/curve.png again from a finished run's episodes.csv and summary.json, and exit");
  args.flag("--list-keys",
            "list every key of a training config (type, default, range, doc) and exit");
  args.parse(argv);
  if (args.flag_set("--list-keys")) {
    // A named default config, not list()'s default argument: GCC 12 takes the temporary's
    // inlined destructor for a read of uninitialised memory (-Wmaybe-uninitialized).
    const rl::TrainConfig defaults;
    std::cout << "keys of a training config (--config FILE.yaml):\n"
              << config::format_params(rl::train_config_params().list(defaults), "  ");
    return 0;
  }
  if (auto dir = args.get_optional("--redraw-curve")) {
    rl::redraw_curve(*dir);
    std::cout << "wrote " << (std::filesystem::path(*dir) / "curve.png").string() << "\n";
    return 0;
  }
  if (args.has("--config") == args.has("--experiment"))
    args.fail("give one of --config FILE or --experiment FILE");

  if (args.has("--experiment")) {
    if (parallel::World::get().parallel())
      args.fail("--experiment runs one process: start it without mpirun");
    rl::Experiment experiment = rl::load_experiment(args.get("--experiment"));
    if (args.has("--steps"))
      experiment.total_steps = args.get_int_between("--steps", 1, rl::kMaxTotalSteps);
    if (args.has("--seed"))
      experiment.seeds = {static_cast<std::uint64_t>(args.get_int_at_least("--seed", 0))};
    rl::RunOptions options;
    options.out_dir = args.get("--out");
    const std::string table = rl::run_experiment(experiment, options, [](const std::string& what) {
      std::cout << "training " << what << std::endl;
    });
    std::cout << table << "wrote " << (options.out_dir / "results.md").string() << ", "
              << (options.out_dir / "curves.png").string() << "\n";
    return 0;
  }

  rl::TrainConfig config = rl::load_train_config(args.get("--config"));
  if (args.has("--seed"))
    config.seed = static_cast<std::uint64_t>(args.get_int_at_least("--seed", 0));
  if (args.has("--steps"))
    config.total_steps = args.get_int_between("--steps", 1, rl::kMaxTotalSteps);
  if (auto model = args.get_optional("--init-from")) config.init_from = *model;
  if (args.has("--threads")) {
    config.threads = args.get_int_in("--threads", 1);
    if (config.threads > 2) args.fail("--threads must be 1 or 2");
  }
  const parallel::World& world = parallel::World::get();
  if (world.parallel() && config.algorithm != "ppo")
    args.fail("mpirun -np N: only PPO trains data-parallel, not " + config.algorithm);
  nn::keep_freed_buffers_in_heap();
  // Rank 0 writes the run; the others train beside it and write into a scratch folder.
  if (world.rank() > 0) {
    return on_every_rank_or_none(
        world, [&] { return run_train_follower(config, world, args.has("--resume")); });
  }
  return on_every_rank_or_none(world, [&] { return run_train_leader(args, config, world); });
}

}  // namespace usv::tools
