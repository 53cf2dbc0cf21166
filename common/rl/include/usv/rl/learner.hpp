#pragma once
// What `usv train` needs from any algorithm: train with callbacks, then the networks to
// save and the name of the one the `policy` planner runs.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "usv/nn/model_file.hpp"
#include "usv/rl/train_config.hpp"
#include "usv/rl/vec_env.hpp"

namespace usv::rl {

// One row of metrics.csv: update, global_step, the algorithm's values, timings.
struct MetricsRow {
  int update = 0;
  long long global_step = 0;
  std::vector<std::pair<std::string, double>> values;  // in column order
  double rollout_seconds = 0.0;                        // acting in the envs
  double update_seconds = 0.0;                         // gradient steps
  double steps_per_second = 0.0;                       // since the previous row
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual void train(const std::function<void(const MetricsRow&)>& on_update,
                     const std::function<void(const EpisodeStats&)>& on_episode) = 0;
  virtual std::vector<nn::NamedNetwork> networks() const = 0;
  // The network whose outputs rank the 8 actions ("actor" logits, "q" values).
  virtual std::string policy_network() const = 0;
  virtual const ObservationSpec& spec() const = 0;
  // Env steps the run will take (total_steps rounded up to whole batches).
  virtual long long planned_steps() const = 0;

  // Checkpoints: PPO has them; the others say so. save_checkpoint() is called between
  // updates (from the on_update callback); resume() before train().
  virtual bool can_checkpoint() const { return false; }
  virtual void save_checkpoint(const std::string& path, const nn::Metadata& metadata) const;
  virtual void resume(const std::string& path);
  // Starts from the networks of the model file at `path` (fresh optimisers, step 0);
  // before train(). Throws nn::ModelFileError naming the file when its observation or
  // architectures differ from this learner's.
  virtual void init_from(const std::string& path);
};

// Throws std::invalid_argument for an algorithm without a learner.
std::unique_ptr<Learner> make_learner(const TrainConfig& config,
                                      const TrainingCharts& charts);

}  // namespace usv::rl
