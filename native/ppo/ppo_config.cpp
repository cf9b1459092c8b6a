#include "native/ppo/ppo_config.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace mmrl::ppo {
namespace {

using nlohmann::json;

// One list of fields, used both ways, so JSON and struct cannot drift apart.
template <class Config, class F>
void for_each_field(Config& c, F&& f) {
  f("env", c.env); f("total_steps", c.total_steps); f("seed", c.seed); f("threads", c.threads);
  f("torch_threads", c.torch_threads);
  f("num_envs", c.num_envs); f("rollout_steps", c.rollout_steps);
  f("hidden", c.hidden); f("activation", c.activation); f("encoder", c.encoder);
  f("init_log_std", c.init_log_std);
  f("obs_clip", c.obs_clip);
  f("learning_rate", c.learning_rate); f("anneal_lr", c.anneal_lr); f("gamma", c.gamma);
  f("gae_lambda", c.gae_lambda); f("update_epochs", c.update_epochs); f("num_minibatches", c.num_minibatches);
  f("clip_coef", c.clip_coef); f("clip_vloss", c.clip_vloss); f("ent_coef", c.ent_coef); f("vf_coef", c.vf_coef);
  f("max_grad_norm", c.max_grad_norm); f("norm_adv", c.norm_adv); f("target_kl", c.target_kl);
  f("eval_episodes", c.eval_episodes); f("eval_seed", c.eval_seed); f("checkpoint_every", c.checkpoint_every);
  f("hit_reward", c.hit_reward); f("curriculum", c.curriculum);
  f("obstacle_count", c.obstacle_count); f("obstacle_arena", c.obstacle_arena);
  f("obstacle_max_speed", c.obstacle_max_speed); f("sensor_lookahead", c.sensor_lookahead);
  f("teacher", c.teacher); f("teacher_labels", c.teacher_labels); f("bc_coef", c.bc_coef); f("bc_steps", c.bc_steps);
  f("teacher_momentum", c.teacher_momentum);
  f("transition_penalty", c.terms.transition_penalty); f("arrival_speed_penalty", c.terms.arrival_speed_penalty);
  f("yaw_rate_penalty", c.terms.yaw_rate_penalty); f("yaw_rate_limit", c.terms.yaw_rate_limit);
}

// Whether the JSON number fits integer type T (nlohmann would wrap or clamp it, UB for floats).
template <class T>
bool fits_integer(const json& j) {
  using L = std::numeric_limits<T>;
  if (j.is_number_unsigned()) return j.get<uint64_t>() <= static_cast<uint64_t>(L::max());
  if (j.is_number_integer()) {
    const int64_t v = j.get<int64_t>();
    return v >= static_cast<int64_t>(L::min()) && (v < 0 || static_cast<uint64_t>(v) <= static_cast<uint64_t>(L::max()));
  }
  const double d = j.get<double>();  // 1e6 is a whole number too; 2^63 and beyond are not an int64
  return std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(L::min()) &&
         d < 2.0 * (static_cast<double>(L::max() / 2 + 1));
}

template <class T>
void read_value(const json& j, const std::string& key, T& out) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (j.is_number() && !fits_integer<T>(j))
      throw std::runtime_error("config: key '" + key + "' = " + j.dump() + " is not a whole number in " +
                               std::to_string(+std::numeric_limits<T>::min()) + ".." +
                               std::to_string(+std::numeric_limits<T>::max()));
  }
  try {
    out = j.get<T>();
  } catch (const std::exception&) {
    throw std::runtime_error("config: key '" + key + "' has the wrong type (" + j.dump() + ")");
  }
}

}  // namespace

std::string to_json(const PpoConfig& config) {
  json j = json::object();
  PpoConfig c = config;
  for_each_field(c, [&](const char* key, auto& v) { j[key] = v; });
  return j.dump(2);
}

PpoConfig config_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("config: not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::runtime_error("config: expected a JSON object");
  PpoConfig c;
  size_t known = 0;
  for_each_field(c, [&](const char* key, auto& v) {
    if (j.contains(key)) { read_value(j[key], key, v); ++known; }
  });
  if (known != j.size()) {
    PpoConfig probe;
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool found = false;
      for_each_field(probe, [&](const char* key, auto&) { found = found || it.key() == key; });
      if (!found) throw std::runtime_error("config: unknown key '" + it.key() + "'");
    }
  }
  validate(c);
  return c;
}

PpoConfig load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("config: cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return config_from_json(ss.str());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void apply_override(PpoConfig& c, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::runtime_error("--set expects key=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  bool found = false;
  std::string names;
  for_each_field(c, [&](const char* name, auto& v) {
    names += std::string(names.empty() ? "" : ", ") + name;
    if (key != name) return;
    found = true;
    using T = std::decay_t<decltype(v)>;
    json value;
    if constexpr (std::is_same_v<T, std::string>) {
      value = text;
    } else {
      try {
        value = json::parse(text);
      } catch (const std::exception&) {
        throw std::runtime_error("--set " + key + ": cannot parse '" + text + "'");
      }
    }
    read_value(value, key, v);
  });
  if (!found) throw std::runtime_error("--set: unknown key '" + key + "' (known: " + names + ")");
  validate(c);
}

int64_t batch_size(const PpoConfig& c) { return static_cast<int64_t>(c.num_envs) * c.rollout_steps; }

void validate(const PpoConfig& c) {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string("config: ") + what);
  };
  need(c.num_envs > 0, "num_envs must be > 0");
  need(c.rollout_steps > 0, "rollout_steps must be > 0");
  need(c.total_steps > 0, "total_steps must be > 0");
  // Upper bounds and finiteness: what a run can hold in memory and time.
  need(c.total_steps <= kMaxTotalSteps, "total_steps must be at most 1e10");
  need(c.threads >= 1 && c.threads <= kMaxThreads, "threads must be in 1..64");
  need(c.torch_threads >= 1 && c.torch_threads <= kMaxThreads, "torch_threads must be in 1..64");
  need(c.num_envs <= 4096 && c.rollout_steps <= 100000 && batch_size(c) <= 10'000'000,
       "num_envs must be at most 4096, rollout_steps at most 100000 and num_envs*rollout_steps at most 1e7");
  need(c.hidden <= 4096, "hidden must be at most 4096");
  need(std::isfinite(c.init_log_std) && c.init_log_std >= -20 && c.init_log_std <= 2, "init_log_std must be in -20..2");
  need(std::isfinite(c.learning_rate) && c.learning_rate <= 1, "learning_rate must be at most 1");
  need(c.update_epochs <= 1000, "update_epochs must be at most 1000");
  need(std::isfinite(c.obs_clip) && std::isfinite(c.clip_coef) && c.clip_coef >= 0 && std::isfinite(c.ent_coef) &&
           std::isfinite(c.vf_coef) && c.vf_coef >= 0 && std::isfinite(c.max_grad_norm) && c.max_grad_norm >= 0 &&
           std::isfinite(c.target_kl) && c.target_kl >= 0,
       "obs_clip, clip_coef, ent_coef, vf_coef, max_grad_norm and target_kl must be finite (and the coefficients >= 0)");
  need(c.eval_episodes <= 100000, "eval_episodes must be at most 100000");
  need(c.checkpoint_every >= 0 && c.checkpoint_every <= 1000000, "checkpoint_every must be in 0..1000000");
  need(c.hidden > 0, "hidden must be > 0");
  need(c.activation == "tanh" || c.activation == "relu", "activation must be \"tanh\" or \"relu\"");
  need(c.encoder == "mlp" || c.encoder == "conv", "encoder must be \"mlp\" or \"conv\"");
  need(c.update_epochs > 0, "update_epochs must be > 0");
  need(c.num_minibatches > 0 && c.num_minibatches <= batch_size(c), "num_minibatches must be in [1, num_envs*rollout_steps]");
  need(c.learning_rate > 0, "learning_rate must be > 0");
  need(c.gamma > 0 && c.gamma <= 1, "gamma must be in (0, 1]");
  need(c.gae_lambda >= 0 && c.gae_lambda <= 1, "gae_lambda must be in [0, 1]");
  need(c.threads > 0, "threads must be > 0");
  need(c.obs_clip >= 0, "obs_clip must be >= 0");
  need(c.eval_episodes > 0, "eval_episodes must be > 0");
  need(c.teacher.empty() || c.teacher == "planner" || c.teacher == "search", "teacher must be \"\", \"planner\" or \"search\"");
  need(c.teacher_labels > 0, "teacher_labels must be > 0");
  need(c.bc_coef >= 0 && std::isfinite(c.bc_coef), "bc_coef must be >= 0");
  need(c.bc_steps >= 0, "bc_steps must be >= 0");
  need(c.teacher_momentum >= 0 && c.teacher_momentum < 1, "teacher_momentum must be in [0, 1)");
  const MotionTerms& t = c.terms;
  need(std::isfinite(t.transition_penalty) && t.transition_penalty >= 0 && t.transition_penalty <= 100 &&
           std::isfinite(t.arrival_speed_penalty) && t.arrival_speed_penalty >= 0 && t.arrival_speed_penalty <= 100,
       "transition_penalty and arrival_speed_penalty must be in 0..100");
  need(std::isfinite(t.yaw_rate_penalty) && t.yaw_rate_penalty >= 0 && t.yaw_rate_penalty <= 100 &&
           std::isfinite(t.yaw_rate_limit) && t.yaw_rate_limit >= 0 && t.yaw_rate_limit <= 100,
       "yaw_rate_penalty and yaw_rate_limit must be in 0..100");
  need(c.obstacle_count <= 10000 && c.obstacle_arena <= 1000 && c.obstacle_max_speed <= 100,
       "obstacle_count must be at most 10000, obstacle_arena at most 1000 m, obstacle_max_speed at most 100 m/s");
  try {
    mmrl::validate(task_options(c).field);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("config: obstacle_count / obstacle_arena / obstacle_max_speed: ") + e.what());
  }
  SensorConfig sensor;
  sensor.lookahead = c.sensor_lookahead;
  try {
    mmrl::validate(sensor);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("config: sensor_lookahead: ") + e.what());
  }
}

tasks::TaskOptions task_options(const PpoConfig& c) {
  tasks::TaskOptions o;
  o.hit_reward = c.hit_reward;
  o.curriculum = c.curriculum;
  o.field.count = c.obstacle_count;
  o.field.arena = c.obstacle_arena;
  o.field.max_speed = c.obstacle_max_speed;
  o.sensor_lookahead = c.sensor_lookahead;
  o.terms = c.terms;
  return o;
}

}  // namespace mmrl::ppo
