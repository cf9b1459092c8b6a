#include "native/ppo/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include <torch/torch.h>

#include "native/ppo/agent.h"
#include "native/ppo/gae.h"
#include "native/ppo/ppo_loss.h"
#include "native/ppo/teacher.h"
#include "shared/anim/rng.h"

namespace mmrl::ppo {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

torch::Tensor as_tensor(float* data, std::vector<int64_t> shape) {
  return torch::from_blob(data, shape, torch::kFloat32);
}

torch::Tensor bytes_tensor(const std::string& s) {
  return torch::from_blob(const_cast<char*>(s.data()), {static_cast<int64_t>(s.size())}, torch::kUInt8).clone();
}
std::string tensor_bytes(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return std::string(reinterpret_cast<const char*>(c.data_ptr<uint8_t>()), static_cast<size_t>(c.numel()));
}
torch::Tensor doubles_tensor(const std::vector<double>& v) {
  return torch::from_blob(const_cast<double*>(v.data()), {static_cast<int64_t>(v.size())}, torch::kFloat64).clone();
}
// A fresh tensor per key: reading into a defined tensor would keep that tensor's dtype.
torch::Tensor read(torch::serialize::InputArchive& archive, const std::string& key) {
  torch::Tensor t;
  archive.read(key, t);
  return t;
}
std::vector<double> tensor_doubles(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous().to(torch::kFloat64);
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}
// The observation normalizer a checkpoint saved, into `norm` (its clip kept); `norm` is left as it
// was if the saved one has another size.
void read_norm(torch::serialize::InputArchive& archive, RunningNorm& norm, const std::string& path) {
  RunningNorm saved = norm;
  saved.mean = tensor_doubles(read(archive, "obs_mean"));
  saved.var = tensor_doubles(read(archive, "obs_var"));
  saved.count = tensor_doubles(read(archive, "obs_count")).at(0);
  if (saved.dims() != norm.dims()) throw std::runtime_error("checkpoint " + path + ": observation size differs");
  norm = saved;
}

}  // namespace

uint64_t iteration_seed(uint64_t seed, int iteration) {
  uint64_t state = seed + 0x9e3779b97f4a7c15ull * static_cast<uint64_t>(iteration);
  return rng::splitmix64(state);
}

namespace {

// Rollout storage, time-major (t * n + i), as CleanRL keeps it.
struct Rollout {
  std::vector<float> obs, actions, logprobs, rewards, dones, values, advantages, returns;
};

// The teacher's labels of one iteration: the raw observations it labelled and its actions there,
// in the policy's unit action space.
struct Labels {
  std::vector<float> raw_obs, u;
  int rows = 0;
};

// What the rollout saw, for the iteration's statistics.
struct RolloutStats {
  int episodes = 0, successes = 0, invalid_actions = 0, cut = 0;  // cut: still running at the end
  double sum_return = 0, sum_length = 0, teacher_seconds = 0;
};

struct UpdateStats {
  double policy_loss = 0, value_loss = 0, entropy = 0, approx_kl = 0, clip_fraction = 0, bc_loss = 0;
};

}  // namespace

struct Trainer::Impl {
  PpoConfig cfg;
  std::unique_ptr<BatchEnv> env;
  int n = 0, d = 0, T = 0;
  static constexpr int A = BatchEnv::action_size();
  mutable Agent agent{nullptr};  // const methods run forwards (no state change)
  std::unique_ptr<torch::optim::Adam> optimizer;
  RunningNorm norm;
  std::mt19937_64 rng;  // action noise and minibatch shuffles (torch's generator only initializes weights)
  int iteration = 0;
  int64_t global_step = 0;
  double wall = 0;

  Rollout buf;
  std::vector<float> raw_obs, last_values;  // the envs' current raw observations; bootstrap values
  std::vector<StepInfo> infos;
  std::vector<float> action_offset, action_scale, env_actions;  // env action = offset + scale * u
  Teacher teacher;  // optional: its labels add a behaviour-cloning term to the loss
  Labels labels;

  int num_iterations() const {
    const int64_t b = batch_size(cfg);
    return static_cast<int>((cfg.total_steps + b - 1) / b);
  }

  void to_env_actions(const float* u, int rows, float* out) const {
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < A; ++j) out[i * A + j] = action_offset[j] + action_scale[j] * u[i * A + j];
  }
  // The inverse, for teacher labels: clamped to +-5 in unit space.
  void to_unit_actions(const float* a, int rows, float* u) const {
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < A; ++j) u[i * A + j] = std::clamp((a[i * A + j] - action_offset[j]) / action_scale[j], -5.0f, 5.0f);
  }

  // Deterministic action (rows x A, unit space) and, if asked, values.
  void forward(const float* obs_norm, int rows, float* mean_out, float* value_out) const {
    torch::InferenceMode guard;
    const torch::Tensor x = as_tensor(const_cast<float*>(obs_norm), {rows, d});
    const torch::Tensor m = agent->mean(x).contiguous();
    std::copy(m.data_ptr<float>(), m.data_ptr<float>() + rows * A, mean_out);
    if (value_out) {
      const torch::Tensor v = agent->value(x).contiguous();
      std::copy(v.data_ptr<float>(), v.data_ptr<float>() + rows, value_out);
    }
  }

  // Learning rate now: linear to zero over the run when annealed.
  double anneal_learning_rate() {
    double lr = cfg.learning_rate;
    if (cfg.anneal_lr) lr *= std::max(0.0, 1.0 - static_cast<double>(iteration) / num_iterations());
    for (auto& group : optimizer->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    return lr;
  }

  // Weight of the behaviour-cloning term now (0: no teacher, or its phase is over).
  double bc_weight() const {
    if (!teacher || cfg.bc_steps <= 0) return 0.0;
    return cfg.bc_coef * std::max(0.0, 1.0 - static_cast<double>(global_step) / static_cast<double>(cfg.bc_steps));
  }

  // The teacher labels a rotating set of `per_step` envs in the state the policy acts in at step t
  // (teacher_labels spread over the rollout), told what the policy's mean would do there.
  void label_states(int t, int per_step, const float* mean) {
    std::vector<int> envs(per_step);
    std::vector<float> students(static_cast<size_t>(per_step) * A), actions(students.size());
    for (int k = 0; k < per_step; ++k) {
      envs[k] = (t * per_step + k) % n;
      to_env_actions(&mean[static_cast<size_t>(envs[k]) * A], 1, &students[static_cast<size_t>(k) * A]);
    }
    teacher(*env, envs.data(), per_step, actions.data(), students.data());
    for (int k = 0; k < per_step; ++k, ++labels.rows) {
      const float* o = &raw_obs[static_cast<size_t>(envs[k]) * d];
      std::copy(o, o + d, &labels.raw_obs[static_cast<size_t>(labels.rows) * d]);
      to_unit_actions(&actions[static_cast<size_t>(k) * A], 1, &labels.u[static_cast<size_t>(labels.rows) * A]);
    }
  }

  // Samples the Gaussian policy around `mean` (rows n) into act, with log-probabilities.
  void sample_actions(const float* mean, mmrl::rng::Normal& normal, float* act, float* logprob) {
    std::vector<float> log_std(A), std_dev(A);
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor ls = agent->log_std.contiguous();
      for (int j = 0; j < A; ++j) log_std[j] = ls.data_ptr<float>()[j], std_dev[j] = std::exp(log_std[j]);
    }
    const float half_log_2pi = 0.5f * std::log(2.0f * static_cast<float>(M_PI));
    for (int i = 0; i < n; ++i) {
      float logp = 0.0f;
      for (int j = 0; j < A; ++j) {
        const float eps = normal(this->rng);
        act[i * A + j] = mean[i * A + j] + std_dev[j] * eps;
        logp += -0.5f * eps * eps - log_std[j] - half_log_2pi;
      }
      logprob[i] = logp;
    }
  }

  // CleanRL's rollout phase: T steps of every env with the sampling policy, then the values to
  // bootstrap the episodes the rollout cuts. Teacher labels are gathered on the way.
  RolloutStats collect_rollout(double bc_w) {
    RolloutStats rs;
    const int per_step = bc_w > 0 ? std::min(n, (cfg.teacher_labels + T - 1) / T) : 0;
    labels.rows = 0;
    labels.raw_obs.resize(static_cast<size_t>(per_step) * T * d);
    labels.u.resize(static_cast<size_t>(per_step) * T * A);
    std::vector<float> mean(static_cast<size_t>(n) * A);
    std::vector<double> ep_return(n, 0.0);
    std::vector<int> ep_length(n, 0);
    mmrl::rng::Normal normal;

    env->reset(iteration_seed(cfg.seed, iteration), raw_obs.data());
    for (int t = 0; t < T; ++t) {
      const size_t row = static_cast<size_t>(t) * n;
      float* obs_t = &buf.obs[row * d];
      norm.update(raw_obs.data(), n);
      norm.normalize(raw_obs.data(), obs_t, n);
      forward(obs_t, n, mean.data(), &buf.values[row]);
      if (per_step > 0) {
        const auto t0 = Clock::now();
        label_states(t, per_step, mean.data());
        rs.teacher_seconds += seconds_since(t0);
      }
      float* act_t = &buf.actions[row * A];
      sample_actions(mean.data(), normal, act_t, &buf.logprobs[row]);
      to_env_actions(act_t, n, env_actions.data());
      env->step(env_actions.data(), raw_obs.data(), infos.data());
      for (int i = 0; i < n; ++i) {
        const StepInfo& info = infos[i];
        buf.rewards[row + i] = info.reward;
        buf.dones[row + i] = info.done ? 1.0f : 0.0f;
        ep_return[i] += info.reward;
        ep_length[i] += 1;
        rs.invalid_actions += info.action_invalid ? 1 : 0;
        if (info.done) {
          rs.episodes += 1;
          rs.successes += info.success ? 1 : 0;
          rs.sum_return += ep_return[i];
          rs.sum_length += ep_length[i];
          ep_return[i] = 0.0;
          ep_length[i] = 0;
        }
      }
    }
    for (int i = 0; i < n; ++i) rs.cut += ep_length[i] > 0 ? 1 : 0;
    // Episodes still running at the end are cut here: bootstrap from the value of where they are.
    std::vector<float> last_obs(static_cast<size_t>(n) * d);
    norm.normalize(raw_obs.data(), last_obs.data(), n);
    forward(last_obs.data(), n, mean.data(), last_values.data());
    global_step += static_cast<int64_t>(n) * T;
    return rs;
  }

  // CleanRL's update phase: epochs of shuffled minibatches of the clipped objective, plus the
  // teacher's cloning term (weight bc_w) on a share of its labels per minibatch.
  UpdateStats update(double bc_w) {
    const int64_t B = static_cast<int64_t>(n) * T;
    const torch::Tensor b_obs = as_tensor(buf.obs.data(), {B, d});
    const torch::Tensor b_actions = as_tensor(buf.actions.data(), {B, A});
    const torch::Tensor b_logprobs = as_tensor(buf.logprobs.data(), {B});
    const torch::Tensor b_advantages = as_tensor(buf.advantages.data(), {B});
    const torch::Tensor b_returns = as_tensor(buf.returns.data(), {B});
    const torch::Tensor b_values = as_tensor(buf.values.data(), {B});
    const int64_t mb_size = B / cfg.num_minibatches;
    std::vector<int64_t> order(B);
    std::iota(order.begin(), order.end(), 0);
    // Teacher labels, normalized with the statistics the rollout ended with.
    std::vector<float> bc_obs(static_cast<size_t>(labels.rows) * d);
    if (labels.rows > 0) norm.normalize(labels.raw_obs.data(), bc_obs.data(), labels.rows);
    const torch::Tensor b_bc_obs = as_tensor(bc_obs.data(), {labels.rows, d});
    const torch::Tensor b_bc_u = as_tensor(labels.u.data(), {labels.rows, A});
    const int64_t bc_mb = bc_w > 0 ? labels.rows / cfg.num_minibatches : 0;
    std::vector<int64_t> bc_order(labels.rows);
    std::iota(bc_order.begin(), bc_order.end(), 0);

    UpdateStats us;
    int updates = 0;
    for (int epoch = 0; epoch < cfg.update_epochs; ++epoch) {
      std::shuffle(order.begin(), order.end(), rng);
      if (bc_mb > 0) std::shuffle(bc_order.begin(), bc_order.end(), rng);
      double epoch_kl = 0;
      int epoch_updates = 0;
      for (int mb = 0; mb < cfg.num_minibatches; ++mb) {
        const torch::Tensor idx = torch::from_blob(order.data() + mb * mb_size, {mb_size}, torch::kInt64);
        const torch::Tensor mb_obs = b_obs.index_select(0, idx);
        const torch::Tensor new_logprob =
            gaussian_log_prob(b_actions.index_select(0, idx), agent->mean(mb_obs), agent->log_std);
        const torch::Tensor entropy = gaussian_entropy(agent->log_std);
        torch::Tensor mb_adv = b_advantages.index_select(0, idx);
        if (cfg.norm_adv) mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8);

        const SurrogateTerms pg = clipped_surrogate(new_logprob, b_logprobs.index_select(0, idx), mb_adv, cfg.clip_coef);
        const torch::Tensor v_loss = value_loss(agent->value(mb_obs), b_values.index_select(0, idx),
                                                b_returns.index_select(0, idx), cfg.clip_coef, cfg.clip_vloss);
        torch::Tensor loss = pg.loss - cfg.ent_coef * entropy + cfg.vf_coef * v_loss;
        if (bc_mb > 0) {
          const torch::Tensor bidx = torch::from_blob(bc_order.data() + mb * bc_mb, {bc_mb}, torch::kInt64);
          const torch::Tensor bc = cloning_loss(agent->mean(b_bc_obs.index_select(0, bidx)), b_bc_u.index_select(0, bidx));
          loss = loss + bc_w * bc;
          us.bc_loss += bc.item<double>();
        }

        optimizer->zero_grad();
        loss.backward();
        torch::nn::utils::clip_grad_norm_(agent->parameters(), cfg.max_grad_norm);
        optimizer->step();

        us.policy_loss += pg.loss.item<double>();
        us.value_loss += v_loss.item<double>();
        us.entropy += entropy.item<double>();
        us.approx_kl += pg.approx_kl;
        us.clip_fraction += pg.clip_fraction;
        epoch_kl += pg.approx_kl;
        ++updates;
        ++epoch_updates;
      }
      if (cfg.target_kl > 0 && epoch_kl / epoch_updates > cfg.target_kl) break;
    }
    for (double* v : {&us.policy_loss, &us.value_loss, &us.entropy, &us.approx_kl, &us.clip_fraction, &us.bc_loss})
      *v /= updates;
    return us;
  }

  // How much of the return the critic accounts for: 1 - Var(returns - values) / Var(returns).
  double explained_variance() const {
    const size_t B = buf.returns.size();
    double mr = 0, mdiff = 0;
    for (size_t k = 0; k < B; ++k) mr += buf.returns[k], mdiff += buf.returns[k] - buf.values[k];
    mr /= B, mdiff /= B;
    double vr = 0, vdiff = 0;
    for (size_t k = 0; k < B; ++k) {
      vr += (buf.returns[k] - mr) * (buf.returns[k] - mr);
      const double e = buf.returns[k] - buf.values[k] - mdiff;
      vdiff += e * e;
    }
    return vr > 0 ? 1.0 - vdiff / vr : 0.0;
  }
};

Trainer::Trainer(const PpoConfig& config, std::unique_ptr<BatchEnv> env) : impl_(std::make_unique<Impl>()) {
  validate(config);
  if (!env) throw std::invalid_argument("Trainer: no environment");
  if (env->size() != config.num_envs)
    throw std::invalid_argument("Trainer: env batch has " + std::to_string(env->size()) + " envs, config says " +
                                std::to_string(config.num_envs));
  Impl& m = *impl_;
  m.cfg = config;
  m.env = std::move(env);
  m.n = m.env->size();
  m.d = m.env->observation_size();
  m.T = config.rollout_steps;
  torch::set_num_threads(config.threads);
  torch::manual_seed(config.seed);
  m.agent = Agent(m.d, Impl::A, config.hidden, config.activation, config.init_log_std);
  m.optimizer = std::make_unique<torch::optim::Adam>(
      m.agent->parameters(), torch::optim::AdamOptions(config.learning_rate).eps(1e-5));
  m.norm = RunningNorm(m.d);
  m.norm.clip = config.obs_clip;
  m.rng.seed(config.seed);
  const size_t steps = static_cast<size_t>(m.T) * m.n;
  for (auto* v : {&m.buf.logprobs, &m.buf.rewards, &m.buf.dones, &m.buf.values, &m.buf.advantages, &m.buf.returns})
    v->resize(steps);
  m.buf.obs.resize(steps * m.d);
  m.buf.actions.resize(steps * Impl::A);
  m.raw_obs.resize(static_cast<size_t>(m.n) * m.d);
  m.last_values.resize(m.n);
  m.infos.resize(m.n);
  m.action_offset.resize(Impl::A);
  m.action_scale.resize(Impl::A);
  m.env->action_affine(m.action_offset.data(), m.action_scale.data());
  m.env_actions.resize(static_cast<size_t>(m.n) * Impl::A);
  if (!config.teacher.empty()) m.teacher = make_teacher(config.teacher, config.threads, config.teacher_momentum);
}

Trainer::~Trainer() = default;

bool Trainer::finished() const { return impl_->global_step >= impl_->cfg.total_steps; }

IterationStats Trainer::iterate() {
  Impl& m = *impl_;
  IterationStats st;
  st.learning_rate = m.anneal_learning_rate();
  st.bc_weight = m.bc_weight();

  const auto t_rollout = Clock::now();
  const RolloutStats rs = m.collect_rollout(st.bc_weight);
  compute_gae(m.buf.rewards.data(), m.buf.values.data(), m.buf.dones.data(), m.last_values.data(), m.T, m.n,
              m.cfg.gamma, m.cfg.gae_lambda, m.buf.advantages.data(), m.buf.returns.data());
  st.rollout_seconds = seconds_since(t_rollout);

  const auto t_update = Clock::now();
  const UpdateStats us = m.update(st.bc_weight);
  st.update_seconds = seconds_since(t_update);

  m.iteration += 1;
  m.wall += st.rollout_seconds + st.update_seconds;
  st.iteration = m.iteration;
  st.steps = m.global_step;
  st.wall_seconds = m.wall;
  st.episodes = rs.episodes;
  st.invalid_actions = rs.invalid_actions;
  if (rs.episodes > 0) {
    st.mean_return = rs.sum_return / rs.episodes;
    st.mean_length = rs.sum_length / rs.episodes;
  }
  // The paper's success ratio: of the episodes collected in this iteration, the share that reached
  // the target. Episodes cut by the rollout's end were collected too and had not (yet) succeeded;
  // leaving them out would count only the quick successes.
  if (rs.episodes + rs.cut > 0) st.success_ratio = static_cast<double>(rs.successes) / (rs.episodes + rs.cut);
  st.policy_loss = us.policy_loss;
  st.value_loss = us.value_loss;
  st.entropy = us.entropy;
  st.approx_kl = us.approx_kl;
  st.clip_fraction = us.clip_fraction;
  st.bc_loss = us.bc_loss;
  st.teacher_seconds = rs.teacher_seconds;
  st.explained_variance = m.explained_variance();
  m.env->end_iteration(st.success_ratio);
  st.level = m.env->level();
  return st;
}

void Trainer::act_mean(const float* obs, int n, float* actions) const {
  std::vector<float> x(static_cast<size_t>(n) * impl_->d);
  impl_->norm.normalize(obs, x.data(), n);
  std::vector<float> u(static_cast<size_t>(n) * Impl::A);
  impl_->forward(x.data(), n, u.data(), nullptr);
  impl_->to_env_actions(u.data(), n, actions);
}

onnx_policy::PolicyWeights Trainer::policy_weights() const {
  const Impl& m = *impl_;
  onnx_policy::PolicyWeights w;
  w.obs_mean.assign(m.norm.mean.begin(), m.norm.mean.end());
  w.obs_std = m.norm.stddev();
  w.obs_clip = m.norm.clip;
  w.activation = m.cfg.activation;
  torch::NoGradGuard no_grad;
  auto dense = [](const torch::nn::Linear& layer) {
    onnx_policy::DenseLayer dl;
    const torch::Tensor weight = layer->weight.contiguous(), bias = layer->bias.contiguous();
    dl.out = static_cast<int>(weight.size(0));
    dl.in = static_cast<int>(weight.size(1));
    dl.weight.assign(weight.data_ptr<float>(), weight.data_ptr<float>() + weight.numel());
    dl.bias.assign(bias.data_ptr<float>(), bias.data_ptr<float>() + bias.numel());
    return dl;
  };
  for (const torch::nn::Linear& layer : {m.agent->actor1, m.agent->actor2, m.agent->actor_out})
    w.layers.push_back(dense(layer));
  // Fold the action affine into the output layer: the exported graph outputs env actions.
  onnx_policy::DenseLayer& out = w.layers.back();
  for (int r = 0; r < out.out; ++r) {
    const int j = r;
    for (int c = 0; c < out.in; ++c) out.weight[static_cast<size_t>(r) * out.in + c] *= m.action_scale[j];
    out.bias[r] = m.action_offset[j] + m.action_scale[j] * out.bias[r];
  }
  w.meta.env = m.env->name();
  w.meta.observation_layout_json = m.env->observation_layout_json();
  w.meta.action_layout_json = ActionLayout::to_json();
  w.meta.training_steps = m.global_step;
  w.meta.seed = m.cfg.seed;
  return w;
}

void Trainer::save_checkpoint(const std::string& path) const {
  const Impl& m = *impl_;
  torch::serialize::OutputArchive archive, model, optim;
  m.agent->save(model);
  m.optimizer->save(optim);
  archive.write("model", model);
  archive.write("optimizer", optim);
  archive.write("obs_mean", doubles_tensor(m.norm.mean));
  archive.write("obs_var", doubles_tensor(m.norm.var));
  archive.write("obs_count", doubles_tensor({m.norm.count}));
  std::ostringstream rng;
  rng << m.rng;
  archive.write("rng", bytes_tensor(rng.str()));
  archive.write("config", bytes_tensor(to_json(m.cfg)));
  archive.write("iteration", torch::tensor(static_cast<int64_t>(m.iteration)));
  archive.write("global_step", torch::tensor(m.global_step));
  archive.write("wall_seconds", doubles_tensor({m.wall}));
  archive.write("level", torch::tensor(static_cast<int64_t>(m.env->level())));
  // Write then rename, so an interrupted save never leaves a half checkpoint behind.
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write checkpoint " + path);
}

PpoConfig Trainer::checkpoint_config(const std::string& path) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    return config_from_json(tensor_bytes(read(archive, "config")));
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint " + path + " is unreadable: " + e.what_without_backtrace());
  }
}

void Trainer::load_checkpoint(const std::string& path) {
  Impl& m = *impl_;
  try {
    torch::serialize::InputArchive archive, model, optim;
    archive.load_from(path);
    torch::Tensor t;
    t = read(archive, "config");
    PpoConfig saved = config_from_json(tensor_bytes(t));
    saved.total_steps = m.cfg.total_steps;  // a resume may extend the run
    saved.checkpoint_every = m.cfg.checkpoint_every;
    if (to_json(saved) != to_json(m.cfg))
      throw std::runtime_error("checkpoint " + path + " was trained with a different config:\n" + to_json(saved));
    archive.read("model", model);
    m.agent->load(model);
    archive.read("optimizer", optim);
    m.optimizer->load(optim);
    read_norm(archive, m.norm, path);
    t = read(archive, "rng");
    std::istringstream rng(tensor_bytes(t));
    rng >> m.rng;
    t = read(archive, "iteration");
    m.iteration = static_cast<int>(t.item<int64_t>());
    t = read(archive, "global_step");
    m.global_step = t.item<int64_t>();
    t = read(archive, "wall_seconds");
    m.wall = tensor_doubles(t).at(0);
    t = read(archive, "level");
    m.env->set_level(static_cast<int>(t.item<int64_t>()));
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint " + path + " is unreadable: " + e.what_without_backtrace());
  }
}

void Trainer::init_from(const std::string& path) {
  Impl& m = *impl_;
  const PpoConfig saved = checkpoint_config(path);
  if (saved.hidden != m.cfg.hidden || saved.activation != m.cfg.activation)
    throw std::runtime_error("--init " + path + ": its network (hidden " + std::to_string(saved.hidden) + ", " +
                             saved.activation + ") differs from this config's");
  try {
    torch::serialize::InputArchive archive, model;
    archive.load_from(path);
    read_norm(archive, m.norm, path);
    archive.read("model", model);
    m.agent->load(model);
    m.env->set_level(static_cast<int>(read(archive, "level").item<int64_t>()));
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint " + path + " is unreadable: " + e.what_without_backtrace());
  }
}

const PpoConfig& Trainer::config() const { return impl_->cfg; }
int Trainer::iteration() const { return impl_->iteration; }
int64_t Trainer::global_step() const { return impl_->global_step; }
double Trainer::wall_seconds() const { return impl_->wall; }
const RunningNorm& Trainer::obs_norm() const { return impl_->norm; }
BatchEnv& Trainer::env() { return *impl_->env; }

std::vector<float> Trainer::flat_parameters() const {
  std::vector<float> out;
  torch::NoGradGuard no_grad;
  for (const auto& p : impl_->agent->parameters()) {
    const torch::Tensor c = p.contiguous();
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

}  // namespace mmrl::ppo
