#include "usv/rl/training_run.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/core/radar.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/parallel/data_parallel.hpp"
#include "usv/rl/curve.hpp"
#include "usv/rl/learner.hpp"
#include "usv/rl/summary.hpp"
#include "usv/scenario/no_go_zones.hpp"

namespace usv::rl {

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

std::ofstream open_out(const std::filesystem::path& p, bool append = false) {
  std::ofstream f(p, append ? std::ios::app : std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write '" + p.string() + "'");
  f << std::setprecision(9);
  return f;
}

// The settings that shape the bytes: all but the length of the run and the threads
// (which give the same bytes), and where the file was.
nlohmann::json resumable_part(nlohmann::json j) {
  for (const char* key : {"total_steps", "threads", "file"}) j.erase(key);
  // Checkpoints written before to_json kept only the training learner's section carry
  // the other learners' sections too; they never shaped the run.
  const std::string algorithm = j.value("algorithm", "");
  for (const auto& other : known_algorithms())
    if (other != algorithm) j.erase(other);
  return j;
}

// The CSVs a run appends to, and the checkpoint metadata key that records each one's size
// when the checkpoint was taken.
constexpr std::pair<const char*, const char*> kRunCsvs[] = {{"metrics.csv", "metrics_csv_bytes"},
                                                            {"episodes.csv", "episodes_csv_bytes"}};

// A run killed after its last checkpoint has appended rows that the resumed run will write
// again (its steps restart at the checkpoint's), the last one perhaps torn mid-line; cut each
// CSV back to its size at the checkpoint. One shorter than that has lost rows: refused.
// Checkpoints written before the sizes were recorded are left as they are.
void cut_csvs_back_to_checkpoint(const nn::Metadata& checkpoint, const std::filesystem::path& dir) {
  for (const auto& [name, key] : kRunCsvs) {
    const auto it = checkpoint.find(key);
    if (it == checkpoint.end()) continue;
    const auto path = dir / name;
    const std::uintmax_t at_checkpoint = std::stoull(it->second);
    std::error_code ec;
    const std::uintmax_t now = std::filesystem::file_size(path, ec);
    if (ec)
      throw std::runtime_error("--resume: cannot read '" + path.string() + "': " + ec.message());
    if (now < at_checkpoint) {
      throw std::runtime_error("--resume: '" + path.string() + "' has " + std::to_string(now) +
                               " bytes, fewer than the " + std::to_string(at_checkpoint) +
                               " it had at the checkpoint: rows were lost since");
    }
    if (now > at_checkpoint) std::filesystem::resize_file(path, at_checkpoint);
  }
}

// A checkpoint that --resume may continue: the env steps it had taken, and its metadata.
struct ResumePoint {
  long long global_step = 0;
  nn::Metadata metadata;
};
ResumePoint check_resumable(const std::string& checkpoint, const nlohmann::json& config) {
  // The error_code overload: a path the file system refuses (past PATH_MAX, a folder without
  // search permission) would otherwise escape as filesystem_error, naming no option.
  std::error_code ec;
  const bool found = std::filesystem::exists(checkpoint, ec);
  if (ec) {
    throw std::runtime_error("--resume: the checkpoint '" + checkpoint +
                             "' cannot be looked up: " + ec.message());
  }
  if (!found) {
    throw std::runtime_error("--resume: no checkpoint '" + checkpoint +
                             "' (a run writes one with --checkpoint-every N)");
  }
  const auto file = nn::load_safetensors(checkpoint);
  const auto it = file.metadata.find("training_config");
  if (it == file.metadata.end())
    throw nn::ModelFileError(checkpoint, "no training_config in the metadata");
  const auto stored = resumable_part(nlohmann::json::parse(it->second));
  const auto now = resumable_part(config);
  if (stored == now) {
    const auto steps = file.metadata.find("global_step");
    if (steps == file.metadata.end())
      throw nn::ModelFileError(checkpoint, "no global_step in the metadata");
    return {std::stoll(steps->second), file.metadata};
  }
  // Name the first top-level key that differs.
  std::string key = "?";
  for (auto i = stored.begin(); i != stored.end(); ++i) {
    if (!now.contains(i.key()) || now.at(i.key()) != i.value()) {
      key = i.key();
      break;
    }
  }
  if (key == "?") {
    for (auto i = now.begin(); i != now.end(); ++i)
      if (!stored.contains(i.key())) key = i.key();
  }
  throw std::invalid_argument(
      "--resume: the checkpoint '" + checkpoint + "' was trained with another config (key \"" +
      key + "\": " + (stored.contains(key) ? stored.at(key).dump() : "absent") + " there, " +
      (now.contains(key) ? now.at(key).dump() : "absent") + " here)");
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (!in.good() && !in.eof()) throw std::runtime_error("--resume: cannot read '" + path + "'");
  return bytes;
}

// Data-parallel: only rank 0's host need hold the run folder. Its checkpoint's two files (the
// networks, the optimiser) are sent to every rank, which writes them into its scratch folder
// at the same name and resumes from them as rank 0 does. One process: nothing to do.
void receive_checkpoint_from_rank_0(const std::string& checkpoint, parallel::World& world) {
  if (!world.parallel()) return;
  for (const std::string& path : {checkpoint, checkpoint + ".optimizer"}) {
    std::string bytes;
    if (world.rank() == 0) bytes = read_whole_file(path);
    world.broadcast_bytes(bytes);
    if (world.rank() == 0) continue;
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw std::runtime_error("--resume: cannot write '" + path + "'");
  }
}

std::string curve_y_label(int window) {
  return "average reward (moving mean of " + std::to_string(window) + " episodes)";
}

// `who` starts the error messages: the option that asked for the file.
std::vector<EpisodeStats> read_episodes_csv(const std::filesystem::path& path,
                                            const std::string& who) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(who + ": cannot read '" + path.string() + "'");
  std::vector<EpisodeStats> out;
  std::string line;
  std::getline(f, line);  // header
  int row = 1;
  while (std::getline(f, line)) {
    ++row;
    std::istringstream s(line);
    EpisodeStats e;
    std::string outcome;
    char c1 = 0, c2 = 0, c3 = 0, c4 = 0;
    s >> e.end_step >> c1 >> e.env >> c2 >> e.episode_return >> c3 >> e.length >> c4;
    std::getline(s, outcome, ',');
    s >> e.chart;
    if (!s || c1 != ',' || c4 != ',') {
      throw std::runtime_error(who + ": " + path.string() + " row " + std::to_string(row) +
                               " is not end_step,env,return,length,outcome,chart");
    }
    e.outcome = outcome == "goal"            ? core::Outcome::kGoal
                : outcome == "collision"     ? core::Outcome::kCollision
                : outcome == "out_of_bounds" ? core::Outcome::kOutOfBounds
                                             : core::Outcome::kTimeout;
    out.push_back(e);
  }
  return out;
}

}  // namespace

TrainingCharts training_charts(const TrainConfig& config) {
  std::vector<std::pair<std::string, std::shared_ptr<const core::Grid>>> sources;
  // A scenario's no-go zones are land on its chart (the loader allows them on one chart only),
  // as for usv eval and the graph: a model is trained on the water it will be run on.
  const std::string scenario_file =
      config.scenario.file.empty() ? std::string("scenario") : config.scenario.file;
  for (const auto& path : config.scenario.chart_paths) {
    sources.emplace_back(path.lexically_normal().string(),
                         std::make_shared<const core::Grid>(scenario::burn_no_go_zones(
                             chart_io::load_chart(path).grid, config.scenario.no_go_zones,
                             path.string(), scenario_file)));
  }
  for (int i = 0; i < config.generated.count; ++i) {
    const std::uint64_t seed = config.generated.seed + static_cast<std::uint64_t>(i);
    sources.emplace_back("archipelago seed " + std::to_string(seed),
                         std::make_shared<const core::Grid>(
                             archipelago::make_archipelago(config.generated.chart, seed)));
  }
  const std::vector<knowledge::KnowledgeConfig> modes =
      config.knowledge.empty() ? std::vector<knowledge::KnowledgeConfig>{config.scenario.knowledge}
                               : config.knowledge;
  TrainingCharts charts;
  for (const auto& [name, grid] : sources) {
    for (const auto& k : modes) {
      const knowledge::World world = knowledge::make_world(grid, k, config.file, name);
      const bool known = k.mode == knowledge::KnowledgeMode::kKnown;
      // One mode keeps the plain file name, as before the knowledge setting existed.
      charts.push_back(
          {modes.size() == 1 && known ? name : name + " [" + knowledge::to_string(k.mode) + "]",
           world.truth, known ? nullptr : world.believed});
    }
  }
  return charts;
}

RunResult run_training(const TrainConfig& config, const RunOptions& options) {
  check_writable_dir(options.out_dir);
  const TrainingCharts charts = training_charts(config);
  // Every chart's radar window is checked before the first step; warned once per distinct
  // warning: the knowledge modes repeat every chart, and generated archipelagos share one cell
  // size.
  std::vector<std::string> warned;
  for (const auto& chart : charts) {
    const std::string blind =
        scenario::check_radar_on_chart(config.scenario, chart.grid->resolution(), chart.name);
    if (options.on_warning) {
      if (blind.empty() || std::find(warned.begin(), warned.end(), blind) != warned.end()) continue;
      warned.push_back(blind);
      options.on_warning(config.file + " on " + chart.name + ": " + blind);
    }
  }
  // A chart file whose geo block says its cells are far from its resolution: said once per file.
  if (options.on_warning) {
    for (const auto& path : config.scenario.chart_paths) {
      const std::string name = path.lexically_normal().string();
      const auto it = std::find_if(charts.begin(), charts.end(), [&](const TrainingChart& c) {
        return c.name == name || c.name.rfind(name + " [", 0) == 0;
      });
      if (it == charts.end()) continue;
      if (const auto off = chart_io::resolution_warning(path, it->grid->width(), it->grid->height(),
                                                        it->grid->resolution()))
        options.on_warning(config.file + ": " + *off);
    }
  }
  const std::unique_ptr<Learner> learner = make_learner(config, charts);
  const auto checkpoint = (options.out_dir / "checkpoint.safetensors").string();
  if ((options.checkpoint_every > 0 || options.resume) && !learner->can_checkpoint()) {
    throw std::invalid_argument("algorithm " + config.algorithm +
                                " has no checkpoints (PPO has): drop --checkpoint-every/--resume");
  }
  const auto cfg_json = to_json(config);
  std::vector<EpisodeStats> episodes;
  long long resumed_at = 0;  // env steps done before this process started
  parallel::World& world = parallel::World::get();
  if (options.resume) {
    // Rank 0 checks its run folder first: its refusal ends every rank (the caller's
    // World::abort_all) while they wait for the checkpoint.
    ResumePoint point;
    if (world.rank() == 0) point = check_resumable(checkpoint, cfg_json);
    receive_checkpoint_from_rank_0(checkpoint, world);
    if (world.rank() > 0) point = check_resumable(checkpoint, cfg_json);
    resumed_at = point.global_step;
    learner->resume(checkpoint);  // before the cut: a checkpoint it refuses leaves the CSVs be
    if (world.rank() == 0) {      // the other ranks' CSVs are scratch, written anew
      cut_csvs_back_to_checkpoint(point.metadata, options.out_dir);
      episodes = read_episodes_csv(options.out_dir / "episodes.csv", "--resume");
    }
  } else if (!config.init_from.empty()) {
    learner->init_from(config.init_from.string());
  }
  auto metrics = open_out(options.out_dir / "metrics.csv", options.resume);
  auto episodes_csv = open_out(options.out_dir / "episodes.csv", options.resume);
  if (!options.resume) episodes_csv << "end_step,env,return,length,outcome,chart\n";
  long long next_checkpoint = options.checkpoint_every;
  // A checkpoint's networks file carries the model file's metadata too, so the policy
  // planner runs a checkpoint as it runs a finished model.
  const nn::Metadata checkpoint_meta = {{"algorithm", config.algorithm},
                                        {"policy_network", learner->policy_network()},
                                        {"observation_spec", to_json(learner->spec()).dump()},
                                        {"training_config", cfg_json.dump()},
                                        {"seed", std::to_string(config.seed)}};
  auto save_checkpoint = [&] {  // with the CSVs' sizes, for a resume after a kill
    nn::Metadata meta = checkpoint_meta;
    for (const auto& [name, key] : kRunCsvs)
      meta[key] = std::to_string(std::filesystem::file_size(options.out_dir / name));
    learner->save_checkpoint(checkpoint, meta);
  };
  const auto t0 = std::chrono::steady_clock::now();
  double update_seconds = 0.0, rollout_seconds = 0.0;
  bool header_written = options.resume;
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
        metrics << ',' << m.rollout_seconds << ',' << m.update_seconds << ',' << m.steps_per_second
                << "\n";
        update_seconds += m.update_seconds;
        rollout_seconds += m.rollout_seconds;
        if (options.checkpoint_every > 0 && m.global_step >= next_checkpoint) {
          metrics.flush();
          episodes_csv.flush();
          save_checkpoint();
          while (next_checkpoint <= m.global_step) next_checkpoint += options.checkpoint_every;
        }
        if (options.on_progress) {
          const std::size_t n = std::min<std::size_t>(episodes.size(), 50);
          double ret = 0.0;
          int goals = 0;
          for (std::size_t i = episodes.size() - n; i < episodes.size(); ++i) {
            ret += episodes[i].episode_return;
            goals += episodes[i].outcome == core::Outcome::kGoal;
          }
          std::ostringstream s;
          s << std::fixed << std::setprecision(1) << "return " << (n ? ret / n : 0.0)
            << "  success " << std::setprecision(0) << (n ? 100.0 * goals / n : 0.0) << "%";
          options.on_progress(m.global_step, s.str());
        }
      },
      [&](const EpisodeStats& e) {
        episodes.push_back(e);
        episodes_csv << e.end_step << ',' << e.env << ',' << e.episode_return << ',' << e.length
                     << ',' << core::outcome_name(e.outcome) << ',' << e.chart << "\n";
      });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The ranks' averaged gradients and identical steps keep one model; checked, so a rank that
  // started or resumed from other weights cannot leave rank 0's model silently wrong.
  if (world.parallel()) {
    nn::ParameterList<float> parameters;
    for (const auto& [name, network] : learner->networks())
      for (const auto& p : network->parameters()) parameters.push_back(p);
    if (!world.same_on_every_rank(parameters)) {
      throw std::runtime_error(
          "data-parallel: the ranks' networks differ after training; no model written");
    }
  }
  metrics.close();
  episodes_csv.close();
  if (!metrics || !episodes_csv)
    throw std::runtime_error("writing the CSV files in '" + options.out_dir.string() + "' failed");

  if (options.checkpoint_every > 0 || options.resume) save_checkpoint();
  const long long steps = learner->planned_steps();
  RunResult result;
  result.model_path = options.out_dir / "model.safetensors";
  nn::save_networks(result.model_path.string(), learner->networks(),
                    {{"algorithm", config.algorithm},
                     {"policy_network", learner->policy_network()},
                     {"observation_spec", to_json(learner->spec()).dump()},
                     {"training_config", cfg_json.dump()},
                     {"seed", std::to_string(config.seed)}});

  // Final figures: the last `window` episodes.
  const std::size_t n =
      std::min<std::size_t>(episodes.size(), static_cast<std::size_t>(config.convergence.window));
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
  s["convergence_step"] =
      convergence_step(episodes, config.convergence.window, config.convergence.band);
  s["convergence_definition"] =
      "end step of the first episode after which the moving average of episode return (window " +
      std::to_string(config.convergence.window) + " episodes) stays within " +
      std::to_string(config.convergence.band) +
      " x (its max - min over the run) of its final value";
  s["final_window_episodes"] = n;
  s["final_mean_return"] = n ? ret / n : 0.0;
  s["final_mean_length"] = n ? len / n : 0.0;
  s["final_success_rate"] = n ? static_cast<double>(goals) / n : 0.0;
  // Per chart (the `chart` column of episodes.csv indexes this list): the same figures
  // over each chart's last `window` episodes, so a multi-chart run shows which chart lags.
  nlohmann::json per_chart = nlohmann::json::array();
  for (std::size_t c = 0; c < charts.size(); ++c) {
    std::vector<const EpisodeStats*> mine;
    for (const auto& e : episodes) {
      if (e.chart == static_cast<int>(c)) mine.push_back(&e);
    }
    const std::size_t m =
        std::min<std::size_t>(mine.size(), static_cast<std::size_t>(config.convergence.window));
    double chart_return = 0.0;
    int chart_goals = 0;
    for (std::size_t i = mine.size() - m; i < mine.size(); ++i) {
      chart_return += mine[i]->episode_return;
      chart_goals += mine[i]->outcome == core::Outcome::kGoal;
    }
    per_chart.push_back({{"chart", charts[c].name},
                         {"episodes", mine.size()},
                         {"final_mean_return", m ? chart_return / m : 0.0},
                         {"final_success_rate", m ? static_cast<double>(chart_goals) / m : 0.0}});
  }
  s["charts"] = per_chart;
  s["wall_seconds"] = wall;
  // Speeds are of this process's part of the run (all of it unless resumed).
  s["resumed_at_step"] = resumed_at;
  s["steps_per_second"] = (steps - resumed_at) / std::max(1e-9, wall);
  s["rollout_steps_per_second"] = (steps - resumed_at) / std::max(1e-9, rollout_seconds);
  s["rollout_seconds"] = rollout_seconds;
  s["update_seconds"] = update_seconds;
  s["threads"] = config.threads;
  // A data-parallel run: steps are all ranks'; episodes and losses are rank 0's.
  if (parallel::World::get().parallel()) s["ranks"] = parallel::World::get().size();
  // Same seed and threads give the same bytes only within one instruction set
  // (cmake/UsvSimd.cmake), so the summary says which one trained the model.
  s["build"] = {{"simd", USV_SIMD_NAME}};
  s["observation_spec"] = to_json(learner->spec());
  s["config"] = cfg_json;
  // What the curve's legend says, so `usv train --redraw-curve` can draw it again.
  s["curve_label"] = learner_name(config, learner->spec()) + " seed " + std::to_string(config.seed);
  {
    auto f = open_out(options.out_dir / "summary.json");
    f << s.dump(2) << "\n";
  }
  const ReturnCurve curve =
      return_curve(episodes, config.convergence.window,
                   learner_name(config, learner->spec()) + " seed " + std::to_string(config.seed));
  draw_curve_png({curve.series}, options.out_dir / "curve.png", curve_y_label(curve.window));
  result.summary = s;
  result.curve = curve.series;
  return result;
}

void redraw_curve(const std::filesystem::path& run_dir, const std::filesystem::path& out) {
  const auto summary_path = run_dir / "summary.json";
  std::ifstream f(summary_path);
  if (!f)
    throw std::runtime_error(summary_path.string() +
                             ": cannot open (not a finished usv train run?)");
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_path.string() + ": not JSON: " + e.what());
  }
  int window = 0;
  std::string label;
  try {
    window = s.at("config").at("convergence").at("window").get<int>();
    // Summaries written before curve_label existed: the algorithm and the seed.
    if (s.contains("curve_label")) {
      label = s["curve_label"].get<std::string>();
    } else {
      std::string name = s.at("algorithm").get<std::string>();
      for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      const auto& conv = s.at("config").at("network").at("conv_channels");
      const bool image = s.at("observation_spec").contains("image");
      label = (!conv.empty() && image ? "CNN-" : "") + name + " seed " +
              std::to_string(s.at("seed").get<long long>());
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_path.string() + ": not a usv train summary: " + e.what());
  }
  const auto episodes = read_episodes_csv(run_dir / "episodes.csv", "usv train --redraw-curve");
  const ReturnCurve curve = return_curve(episodes, window, label);
  draw_curve_png({curve.series}, out.empty() ? run_dir / "curve.png" : out,
                 curve_y_label(curve.window));
}

std::string learner_name(const TrainConfig& config, const ObservationSpec& spec) {
  std::string name = config.algorithm;
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const bool convolutional = !config.network.conv_channels.empty() && spec.image_side() > 0;
  return convolutional ? "CNN-" + name : name;
}

Experiment load_experiment(const std::filesystem::path& path) {
  const auto node = config::ConfigNode::load_file(path);
  node.allow_only({"runs", "seeds", "total_steps"});
  Experiment e;
  for (const auto& run : node.elements("runs")) {
    run.allow_only({"name", "config"});
    const auto name = run.required<std::string>("name");
    if (name.empty() || name.find('/') != std::string::npos)
      run.fail("name", "must be non-empty without '/'");
    e.runs.push_back({name, run.resolve_path(run.required<std::string>("config"))});
  }
  if (e.runs.empty()) node.fail("runs", "needs at least one run");
  if (node.has("seeds")) {
    e.seeds.clear();
    for (int s : node.required<std::vector<int>>("seeds")) {
      if (s < 0) node.fail("seeds", "seeds must not be negative");
      e.seeds.push_back(static_cast<std::uint64_t>(s));
    }
    if (e.seeds.empty()) node.fail("seeds", "needs at least one seed");
  }
  e.total_steps = node.optional<long long>("total_steps", 0);
  if (e.total_steps < 0 || e.total_steps > kMaxTotalSteps)
    node.fail("total_steps", "must be 1.." + std::to_string(kMaxTotalSteps) + " (or absent), got " +
                                 std::to_string(e.total_steps));
  return e;
}

namespace {
std::pair<double, double> mean_std(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0};
}
std::string fmt(std::pair<double, double> ms, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << ms.first << " ± " << ms.second;
  return s.str();
}
}  // namespace

std::string run_experiment(const Experiment& experiment, const RunOptions& options,
                           const std::function<void(const std::string&)>& on_run) {
  check_writable_dir(options.out_dir);
  std::ostringstream table;
  table << "| learner | seeds | convergence step | final mean return | success rate | wall s | "
           "steps/s |\n"
        << "|---|---|---|---|---|---|---|\n";
  std::vector<CurveSeries> curves;
  for (const auto& run : experiment.runs) {
    std::vector<double> conv, ret, success, wall, rate;
    std::vector<CurveSeries> seed_curves;
    for (const auto seed : experiment.seeds) {
      TrainConfig config = load_train_config(run.config);
      config.seed = seed;
      if (experiment.total_steps > 0) config.total_steps = experiment.total_steps;
      RunOptions one = options;
      one.out_dir = options.out_dir / (run.name + "_seed" + std::to_string(seed));
      if (on_run) on_run(run.name + " seed " + std::to_string(seed));
      const RunResult r = run_training(config, one);
      conv.push_back(static_cast<double>(r.summary["convergence_step"].get<long long>()));
      ret.push_back(r.summary["final_mean_return"].get<double>());
      success.push_back(r.summary["final_success_rate"].get<double>());
      wall.push_back(r.summary["wall_seconds"].get<double>());
      rate.push_back(r.summary["steps_per_second"].get<double>());
      seed_curves.push_back(r.curve);
    }
    table << "| " << run.name << " | " << experiment.seeds.size() << " | " << fmt(mean_std(conv), 0)
          << " | " << fmt(mean_std(ret), 1) << " | " << fmt(mean_std(success), 2) << " | "
          << fmt(mean_std(wall), 1) << " | " << fmt(mean_std(rate), 0) << " |\n";
    // Seed-mean curve on a common grid of 200 step values (each seed's curve is a step
    // function of its episode end steps).
    CurveSeries mean;
    mean.label = run.name;
    double x_max = 0.0;
    for (const auto& c : seed_curves) {
      if (!c.steps.empty()) x_max = std::max(x_max, c.steps.back());
    }
    for (int k = 1; k <= 200; ++k) {
      const double x = x_max * k / 200.0;
      double sum = 0.0, low = std::numeric_limits<double>::infinity(), high = -low;
      int count = 0;
      for (const auto& c : seed_curves) {
        const auto it = std::upper_bound(c.steps.begin(), c.steps.end(), x);
        if (it == c.steps.begin()) continue;
        const double v = c.values[static_cast<std::size_t>(it - c.steps.begin() - 1)];
        sum += v;
        low = std::min(low, v);
        high = std::max(high, v);
        ++count;
      }
      if (count > 0) {
        mean.steps.push_back(x);
        mean.values.push_back(sum / count);
        mean.band_low.push_back(low);  // the spread over seeds: lowest and highest
        mean.band_high.push_back(high);
      }
    }
    curves.push_back(mean);
  }
  {
    auto f = open_out(options.out_dir / "results.md");
    f << table.str();
  }
  draw_curve_png(curves, options.out_dir / "curves.png",
                 "average reward (mean over seeds; band: lowest to highest seed)");
  return table.str();
}

}  // namespace usv::rl
