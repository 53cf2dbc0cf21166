#include "usv/rl/train_config.hpp"

#include <algorithm>

namespace usv::rl {

std::vector<std::string> known_algorithms() { return {"dqn", "ppo", "sac"}; }

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

template <class T>
T positive(const config::ConfigNode& node, const std::string& key, T fallback) {
  const T v = node.optional<T>(key, fallback);
  if (!(v > 0)) node.fail(key, "must be positive, got " + std::to_string(v));
  return v;
}

double in_unit(const config::ConfigNode& node, const std::string& key, double fallback) {
  const double v = node.optional<double>(key, fallback);
  if (v < 0.0 || v > 1.0) node.fail(key, "must be in [0, 1], got " + std::to_string(v));
  return v;
}

std::vector<int> widths(const config::ConfigNode& node, const std::string& key,
                        const std::vector<int>& fallback) {
  const auto v = node.optional<std::vector<int>>(key, fallback);
  for (int w : v) {
    if (w <= 0) node.fail(key, "every width must be positive, got " + std::to_string(w));
  }
  return v;
}

PpoConfig read_ppo(const config::ConfigNode& n) {
  n.allow_only({"n_envs", "n_steps", "epochs", "minibatches", "gamma", "gae_lambda", "clip",
                "entropy_coef", "value_coef", "max_grad_norm", "actor_lr", "critic_lr", "anneal_lr",
                "normalize_advantages", "reward_scale"});
  PpoConfig c;
  c.n_envs = positive<int>(n, "n_envs", c.n_envs);
  c.n_steps = positive<int>(n, "n_steps", c.n_steps);
  c.epochs = positive<int>(n, "epochs", c.epochs);
  c.minibatches = positive<int>(n, "minibatches", c.minibatches);
  if (c.minibatches > c.batch()) n.fail("minibatches", "more minibatches than samples in a batch");
  c.gamma = in_unit(n, "gamma", c.gamma);
  c.gae_lambda = in_unit(n, "gae_lambda", c.gae_lambda);
  c.clip = positive<double>(n, "clip", c.clip);
  c.entropy_coef = n.optional<double>("entropy_coef", c.entropy_coef);
  c.value_coef = positive<double>(n, "value_coef", c.value_coef);
  c.max_grad_norm = positive<double>(n, "max_grad_norm", c.max_grad_norm);
  c.actor_lr = positive<double>(n, "actor_lr", c.actor_lr);
  c.critic_lr = positive<double>(n, "critic_lr", c.critic_lr);
  c.anneal_lr = n.optional<bool>("anneal_lr", c.anneal_lr);
  c.normalize_advantages = n.optional<bool>("normalize_advantages", c.normalize_advantages);
  c.reward_scale = positive<double>(n, "reward_scale", c.reward_scale);
  return c;
}

// The replay, target and logging keys DQN and SAC share: same names, same checks.
const std::vector<std::string> kOffPolicyKeys{
    "n_envs", "buffer_size", "learning_starts", "batch_size", "train_frequency",
    "target_update_interval", "tau", "gamma", "max_grad_norm", "log_interval", "reward_scale"};

template <class OffPolicyConfig>
void read_off_policy_keys(const config::ConfigNode& n, OffPolicyConfig& c) {
  c.n_envs = positive<int>(n, "n_envs", c.n_envs);
  c.buffer_size = positive<int>(n, "buffer_size", c.buffer_size);
  c.learning_starts = n.optional<long long>("learning_starts", c.learning_starts);
  if (c.learning_starts < 0) n.fail("learning_starts", "must not be negative");
  c.batch_size = positive<int>(n, "batch_size", c.batch_size);
  c.train_frequency = positive<int>(n, "train_frequency", c.train_frequency);
  c.target_update_interval =
      positive<long long>(n, "target_update_interval", c.target_update_interval);
  c.tau = in_unit(n, "tau", c.tau);
  if (c.tau <= 0) n.fail("tau", "must be positive");
  c.gamma = in_unit(n, "gamma", c.gamma);
  c.max_grad_norm = positive<double>(n, "max_grad_norm", c.max_grad_norm);
  c.log_interval = positive<long long>(n, "log_interval", c.log_interval);
  c.reward_scale = positive<double>(n, "reward_scale", c.reward_scale);
}

std::vector<std::string> with_off_policy_keys(const std::vector<std::string>& own) {
  std::vector<std::string> keys = kOffPolicyKeys;
  keys.insert(keys.end(), own.begin(), own.end());
  return keys;
}

DqnConfig read_dqn(const config::ConfigNode& n) {
  n.allow_only(with_off_policy_keys({"learning_rate", "epsilon_start", "epsilon_end",
                                     "exploration_fraction", "double_dqn", "huber_delta"}));
  DqnConfig c;
  read_off_policy_keys(n, c);
  c.learning_rate = positive<double>(n, "learning_rate", c.learning_rate);
  c.epsilon_start = in_unit(n, "epsilon_start", c.epsilon_start);
  c.epsilon_end = in_unit(n, "epsilon_end", c.epsilon_end);
  c.exploration_fraction = in_unit(n, "exploration_fraction", c.exploration_fraction);
  c.double_dqn = n.optional<bool>("double_dqn", c.double_dqn);
  c.huber_delta = positive<double>(n, "huber_delta", c.huber_delta);
  return c;
}

SacConfig read_sac(const config::ConfigNode& n) {
  n.allow_only(with_off_policy_keys(
      {"actor_lr", "critic_lr", "alpha_lr", "alpha", "autotune", "target_entropy_scale"}));
  SacConfig c;
  read_off_policy_keys(n, c);
  c.actor_lr = positive<double>(n, "actor_lr", c.actor_lr);
  c.critic_lr = positive<double>(n, "critic_lr", c.critic_lr);
  c.alpha_lr = positive<double>(n, "alpha_lr", c.alpha_lr);
  c.alpha = positive<double>(n, "alpha", c.alpha);
  c.autotune = n.optional<bool>("autotune", c.autotune);
  c.target_entropy_scale = in_unit(n, "target_entropy_scale", c.target_entropy_scale);
  return c;
}

}  // namespace

TrainConfig load_train_config(const std::filesystem::path& path) {
  return read_train_config(config::ConfigNode::load_file(path));
}

TrainConfig read_train_config(const config::ConfigNode& node) {
  if (!node.is_map()) node.fail("", "a training config must be a mapping");
  node.allow_only({"algorithm", "scenario", "seed", "total_steps", "threads", "observation",
                   "network", "shaping", "knowledge", "generated", "ppo", "dqn", "sac",
                   "convergence"});
  TrainConfig c;
  c.file = node.file();
  c.algorithm = node.required<std::string>("algorithm");
  const auto known = known_algorithms();
  if (std::find(known.begin(), known.end(), c.algorithm) == known.end()) {
    node.fail("algorithm",
              "unknown algorithm \"" + c.algorithm + "\" (known: " + joined(known) + ")");
  }
  c.scenario_path = node.resolve_path(node.required<std::string>("scenario"));
  c.scenario = scenario::load_scenario(c.scenario_path);
  c.seed = node.optional<unsigned long long>("seed", c.seed);
  c.total_steps = positive<long long>(node, "total_steps", c.total_steps);
  c.threads = node.optional<int>("threads", c.threads);
  if (c.threads < 1 || c.threads > 2)
    node.fail("threads", "must be 1 or 2, got " + std::to_string(c.threads));

  if (auto obs = node.optional_child("observation")) {
    obs->allow_only({"mode", "sensing", "crop_radius", "guided", "route_lookahead", "coarse_scale"});
    const auto mode = obs->optional<std::string>("mode", "paper");
    try {
      c.observation_mode = observation_mode_from_string(mode);
    } catch (const std::invalid_argument& e) {
      obs->fail("mode", e.what());
    }
    c.sensing = obs->optional<bool>("sensing", c.sensing);
    const bool belief = c.observation_mode == ObservationMode::kBelief;
    for (const char* key : {"crop_radius", "guided", "route_lookahead", "coarse_scale"}) {
      if (!belief && obs->has(key)) obs->fail(key, "is a setting of mode belief only");
    }
    if (belief) {
      if (!c.sensing) obs->fail("sensing", "mode belief builds its map from the radar: sensing must be true");
      c.memory.crop_radius = obs->optional<int>("crop_radius", c.memory.crop_radius);
      if (c.memory.crop_radius < 1 || c.memory.crop_radius > 32)
        obs->fail("crop_radius", "must be 1..32 cells, got " + std::to_string(c.memory.crop_radius));
      c.memory.guided = obs->optional<bool>("guided", c.memory.guided);
      c.memory.route_lookahead = positive<int>(*obs, "route_lookahead", c.memory.route_lookahead);
      c.memory.coarse_scale = obs->optional<int>("coarse_scale", 0);
      if (c.memory.coarse_scale != 0 && (c.memory.coarse_scale < 2 || c.memory.coarse_scale > 16))
        obs->fail("coarse_scale", "must be 0 (off) or 2..16 cells per block, got " +
                                      std::to_string(c.memory.coarse_scale));
    }
  }
  if (node.has("knowledge")) {
    for (const auto& k : node.elements("knowledge"))
      c.knowledge.push_back(knowledge::read_knowledge_config(k));
    if (c.knowledge.empty())
      node.fail("knowledge", "must list at least one knowledge block ({mode: known}, ...)");
  }
  if (auto gen = node.optional_child("generated")) {
    gen->allow_only({"count", "seed", "chart"});
    c.generated.count = gen->optional<int>("count", 0);
    if (c.generated.count < 0 || c.generated.count > 1000)
      gen->fail("count", "must be 0..1000, got " + std::to_string(c.generated.count));
    c.generated.seed = gen->optional<unsigned long long>("seed", c.generated.seed);
    if (auto chart = gen->optional_child("chart"))
      c.generated.chart = archipelago::read_archipelago_config(*chart);
  }
  if (auto sh = node.optional_child("shaping")) {
    sh->allow_only({"geodesic_per_cell"});
    c.geodesic_shaping = sh->optional<double>("geodesic_per_cell", 0.0);
    if (!(c.geodesic_shaping >= 0.0) || c.geodesic_shaping > 100.0)
      sh->fail("geodesic_per_cell", "must be 0..100, got " + std::to_string(c.geodesic_shaping));
  }
  if (auto net = node.optional_child("network")) {
    net->allow_only({"conv_channels", "hidden", "activation", "conv_stride"});
    c.network.conv_stride = net->optional<int>("conv_stride", c.network.conv_stride);
    if (c.network.conv_stride < 1 || c.network.conv_stride > 2)
      net->fail("conv_stride", "must be 1 or 2, got " + std::to_string(c.network.conv_stride));
    c.network.conv_channels = widths(*net, "conv_channels", c.network.conv_channels);
    c.network.hidden = widths(*net, "hidden", c.network.hidden);
    const auto act = net->optional<std::string>("activation", "tanh");
    if (act != "tanh" && act != "relu")
      net->fail("activation", "unknown activation \"" + act + "\" (known: tanh, relu)");
    c.network.activation = act == "tanh" ? nn::Activation::tanh : nn::Activation::relu;
  }
  if (auto ppo = node.optional_child("ppo")) c.ppo = read_ppo(*ppo);
  if (auto dqn = node.optional_child("dqn")) c.dqn = read_dqn(*dqn);
  if (auto sac = node.optional_child("sac")) c.sac = read_sac(*sac);
  if (auto conv = node.optional_child("convergence")) {
    conv->allow_only({"window", "band"});
    c.convergence.window = positive<int>(*conv, "window", c.convergence.window);
    c.convergence.band = positive<double>(*conv, "band", c.convergence.band);
  }
  return c;
}

namespace {
nlohmann::json knowledge_json(const knowledge::KnowledgeConfig& k) {
  const auto& p = k.perturbations;
  return {{"mode", knowledge::to_string(k.mode)},
          {"seed", k.seed},
          {"phantom_land", p.phantom_land},
          {"phantom_radius_cells", p.phantom_radius_cells},
          {"uncharted_islands", p.uncharted_islands},
          {"max_island_cells", p.max_island_cells},
          {"uncharted_rocks", p.uncharted_rocks},
          {"rock_max_cells", p.rock_max_cells},
          {"coastline_shift_cells", p.coastline_shift_cells},
          {"unknown_regions", p.unknown_regions},
          {"unknown_radius_cells", p.unknown_radius_cells}};
}
nlohmann::json archipelago_json(const archipelago::ArchipelagoConfig& a) {
  return {{"width", a.width},         {"height", a.height},   {"resolution_m", a.resolution_m},
          {"land_share", a.land_share}, {"feature_cells", a.feature_cells},
          {"channels", a.channels},   {"bays", a.bays},       {"rocks", a.rocks},
          {"land_border", a.land_border}};
}
}  // namespace

nlohmann::json to_json(const TrainConfig& c) {
  const auto& p = c.ppo;
  nlohmann::json j = {{"file", c.file},
          {"algorithm", c.algorithm},
          {"scenario", c.scenario_path.string()},
          {"seed", c.seed},
          {"total_steps", c.total_steps},
          {"threads", c.threads},
          {"observation", {{"mode", to_string(c.observation_mode)}, {"sensing", c.sensing}}},
          {"network",
           {{"conv_channels", c.network.conv_channels},
            {"hidden", c.network.hidden},
            {"activation", nn::to_string(c.network.activation)}}},
          {"ppo",
           {{"n_envs", p.n_envs},
            {"n_steps", p.n_steps},
            {"epochs", p.epochs},
            {"minibatches", p.minibatches},
            {"gamma", p.gamma},
            {"gae_lambda", p.gae_lambda},
            {"clip", p.clip},
            {"entropy_coef", p.entropy_coef},
            {"value_coef", p.value_coef},
            {"max_grad_norm", p.max_grad_norm},
            {"actor_lr", p.actor_lr},
            {"critic_lr", p.critic_lr},
            {"anneal_lr", p.anneal_lr},
            {"normalize_advantages", p.normalize_advantages},
            {"reward_scale", p.reward_scale}}},
          {"dqn",
           {{"n_envs", c.dqn.n_envs},
            {"buffer_size", c.dqn.buffer_size},
            {"learning_starts", c.dqn.learning_starts},
            {"batch_size", c.dqn.batch_size},
            {"train_frequency", c.dqn.train_frequency},
            {"target_update_interval", c.dqn.target_update_interval},
            {"tau", c.dqn.tau},
            {"learning_rate", c.dqn.learning_rate},
            {"gamma", c.dqn.gamma},
            {"epsilon_start", c.dqn.epsilon_start},
            {"epsilon_end", c.dqn.epsilon_end},
            {"exploration_fraction", c.dqn.exploration_fraction},
            {"double_dqn", c.dqn.double_dqn},
            {"huber_delta", c.dqn.huber_delta},
            {"max_grad_norm", c.dqn.max_grad_norm},
            {"log_interval", c.dqn.log_interval},
            {"reward_scale", c.dqn.reward_scale}}},
          {"sac",
           {{"n_envs", c.sac.n_envs},
            {"buffer_size", c.sac.buffer_size},
            {"learning_starts", c.sac.learning_starts},
            {"batch_size", c.sac.batch_size},
            {"train_frequency", c.sac.train_frequency},
            {"target_update_interval", c.sac.target_update_interval},
            {"tau", c.sac.tau},
            {"actor_lr", c.sac.actor_lr},
            {"critic_lr", c.sac.critic_lr},
            {"alpha_lr", c.sac.alpha_lr},
            {"gamma", c.sac.gamma},
            {"alpha", c.sac.alpha},
            {"autotune", c.sac.autotune},
            {"target_entropy_scale", c.sac.target_entropy_scale},
            {"max_grad_norm", c.sac.max_grad_norm},
            {"log_interval", c.sac.log_interval},
            {"reward_scale", c.sac.reward_scale}}},
          {"convergence", {{"window", c.convergence.window}, {"band", c.convergence.band}}}};
  // Keys newer than the shipped models are written only when they are set, so a config
  // without them gives the same model bytes as before they existed.
  if (c.observation_mode == ObservationMode::kBelief) {
    j["observation"]["crop_radius"] = c.memory.crop_radius;
    j["observation"]["guided"] = c.memory.guided;
    j["observation"]["route_lookahead"] = c.memory.route_lookahead;
    j["observation"]["coarse_scale"] = c.memory.coarse_scale;
  }
  if (c.network.conv_stride != 1) j["network"]["conv_stride"] = c.network.conv_stride;
  if (c.geodesic_shaping != 0.0) j["shaping"] = {{"geodesic_per_cell", c.geodesic_shaping}};
  if (!c.knowledge.empty()) {
    j["knowledge"] = nlohmann::json::array();
    for (const auto& k : c.knowledge) j["knowledge"].push_back(knowledge_json(k));
  }
  if (c.generated.count > 0) {
    j["generated"] = {{"count", c.generated.count}, {"seed", c.generated.seed},
                      {"chart", archipelago_json(c.generated.chart)}};
  }
  return j;
}

ObservationSpec observation_spec_for(const TrainConfig& config, const core::Grid& grid) {
  return make_observation_spec(config.observation_mode, config.sensing, grid,
                               config.scenario.episode, config.memory);
}

}  // namespace usv::rl
