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
#include "shared/io/atomic_file.h"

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
  uint64_t z = seed + 0x9e3779b97f4a7c15ull * static_cast<uint64_t>(iteration + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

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

  // Rollout storage, time-major (t * n + i).
  std::vector<float> obs, actions, logprobs, rewards, dones, values;
  std::vector<float> raw_obs, advantages, returns, last_values;
  std::vector<StepInfo> infos;
  std::vector<float> action_offset, action_scale, env_actions;  // env action = offset + scale * u
  // Teacher labels of this iteration: raw observations and the teacher's actions in unit space.
  Teacher teacher;
  std::vector<float> bc_raw_obs, bc_u;
  // teacher_ranking: every candidate of each label, unit actions (rows x K x A) and the gate's target
  // probabilities (rows x K).
  Ranking ranking;
  std::vector<float> bc_cand_u, bc_cand_p;
  // Aggregated labels (teacher_buffer > 0): a ring of raw observations and unit actions, sized once
  // in the constructor; agg_rows of them are filled, agg_next is written next.
  std::vector<float> agg_raw_obs, agg_u;
  int64_t agg_rows = 0, agg_next = 0;

  void aggregate(int rows) {
    const int64_t cap = cfg.teacher_buffer;
    for (int r = 0; r < rows; ++r) {
      std::copy_n(&bc_raw_obs[static_cast<size_t>(r) * d], d, &agg_raw_obs[static_cast<size_t>(agg_next) * d]);
      std::copy_n(&bc_u[static_cast<size_t>(r) * A], A, &agg_u[static_cast<size_t>(agg_next) * A]);
      agg_next = (agg_next + 1) % cap;
      agg_rows = std::min(agg_rows + 1, cap);
    }
  }

  // Weight of the behaviour-cloning term now (0: no teacher, or its phase is over).
  double bc_weight() const {
    if (!teacher || cfg.bc_steps <= 0) return 0.0;
    return cfg.bc_coef * std::max(0.0, 1.0 - static_cast<double>(global_step) / static_cast<double>(cfg.bc_steps));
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

  int num_iterations() const {
    const int64_t b = batch_size(cfg);
    return static_cast<int>((cfg.total_steps + b - 1) / b);
  }

  // Deterministic action (mean_out, rows x A) and values; with a mixture, also every component's
  // mean (rows x K x A) and gate logit (rows x K) when asked.
  void forward(const float* obs_norm, int rows, float* mean_out, float* value_out, float* means_out = nullptr,
               float* logits_out = nullptr) const {
    torch::InferenceMode guard;
    const torch::Tensor x = as_tensor(const_cast<float*>(obs_norm), {rows, d});
    torch::Tensor m;
    if (cfg.mixture > 1 && means_out) {
      const MixtureHeads h = agent->heads(x);
      m = most_probable_mean(h).contiguous();
      const torch::Tensor all = h.means.contiguous(), lg = h.logits.contiguous();
      std::copy(all.data_ptr<float>(), all.data_ptr<float>() + all.numel(), means_out);
      std::copy(lg.data_ptr<float>(), lg.data_ptr<float>() + lg.numel(), logits_out);
    } else {
      m = agent->mean(x).contiguous();
    }
    std::copy(m.data_ptr<float>(), m.data_ptr<float>() + rows * A, mean_out);
    if (value_out) {
      const torch::Tensor v = agent->value(x).contiguous();
      std::copy(v.data_ptr<float>(), v.data_ptr<float>() + rows, value_out);
    }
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
  torch::set_num_threads(config.torch_threads);
  torch::manual_seed(config.seed);
  m.agent = Agent(m.d, Impl::A, config.hidden, config.activation, config.init_log_std, config.mixture);
  if (config.final_std > 0) m.agent->log_std.requires_grad_(false);  // scheduled, not learned (iterate)
  m.optimizer = std::make_unique<torch::optim::Adam>(
      m.agent->parameters(), torch::optim::AdamOptions(config.learning_rate).eps(1e-5));
  m.norm = RunningNorm(m.d);
  m.norm.clip = config.obs_clip;
  m.rng.seed(config.seed);
  const size_t steps = static_cast<size_t>(m.T) * m.n;
  m.obs.resize(steps * m.d);
  m.actions.resize(steps * Impl::A);
  m.logprobs.resize(steps);
  m.rewards.resize(steps);
  m.dones.resize(steps);
  m.values.resize(steps);
  m.advantages.resize(steps);
  m.returns.resize(steps);
  m.raw_obs.resize(static_cast<size_t>(m.n) * m.d);
  m.last_values.resize(m.n);
  m.infos.resize(m.n);
  m.action_offset.resize(Impl::A);
  m.action_scale.resize(Impl::A);
  m.env->action_affine(m.action_offset.data(), m.action_scale.data());
  m.env_actions.resize(static_cast<size_t>(m.n) * Impl::A);
  m.agg_raw_obs.resize(static_cast<size_t>(config.teacher_buffer) * m.d);
  m.agg_u.resize(static_cast<size_t>(config.teacher_buffer) * Impl::A);
  if (!config.teacher.empty())
    m.teacher = make_teacher(config.teacher, config.threads, config.teacher_momentum, config.teacher_agree,
                             config.teacher_agree_heading);
  if (config.teacher_ranking) {
    m.ranking = make_ranking_teacher(config.teacher, config.threads, config.teacher_momentum);
    if (m.ranking.size != config.mixture)
      throw std::invalid_argument("Trainer: teacher_ranking needs mixture " + std::to_string(m.ranking.size) +
                                  " (one component per planner candidate), config says " + std::to_string(config.mixture));
  }
}

Trainer::~Trainer() = default;

bool Trainer::finished() const { return impl_->global_step >= impl_->cfg.total_steps; }

IterationStats Trainer::iterate() {
  Impl& m = *impl_;
  const PpoConfig& c = m.cfg;
  const int n = m.n, d = m.d, T = m.T, A = Impl::A;
  IterationStats st;

  // Learning-rate annealing (linear to zero over the run).
  double lr = c.learning_rate;
  if (c.anneal_lr) lr *= std::max(0.0, 1.0 - static_cast<double>(m.iteration) / m.num_iterations());
  for (auto& group : m.optimizer->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
  st.learning_rate = lr;
  if (c.final_std > 0) {
    // Linear in std, from exp(init_log_std) at step 0 to final_std at total_steps.
    const double frac = std::min(1.0, static_cast<double>(m.global_step) / c.total_steps);
    const double sd = std::exp(static_cast<double>(c.init_log_std)) * (1.0 - frac) + c.final_std * frac;
    torch::NoGradGuard no_grad;
    m.agent->log_std.fill_(std::log(sd));
  }

  // ---- Rollout: one batched forward per step for all envs.
  const auto t_rollout = Clock::now();
  std::vector<float> log_std(A), std_dev(A);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor ls = m.agent->log_std.contiguous();
    for (int j = 0; j < A; ++j) log_std[j] = ls.data_ptr<float>()[j], std_dev[j] = std::exp(log_std[j]);
  }
  const float half_log_2pi = 0.5f * std::log(2.0f * static_cast<float>(M_PI));
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> mean(static_cast<size_t>(n) * A);
  const int K = c.mixture;
  std::vector<float> comp_means(K > 1 ? static_cast<size_t>(n) * K * A : 0), comp_logits(K > 1 ? static_cast<size_t>(n) * K : 0);
  std::vector<double> comp_logp(K);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> ep_return(n, 0.0);
  std::vector<int> ep_length(n, 0);
  double sum_return = 0, sum_length = 0;
  int successes = 0;

  // Teacher: per step, a rotating set of envs is labelled (teacher_labels spread over the rollout).
  const double bc_weight = m.bc_weight();
  const int labels_per_step = bc_weight > 0 ? std::min(n, (c.teacher_labels + T - 1) / T) : 0;
  int bc_rows = 0;
  m.bc_raw_obs.resize(static_cast<size_t>(labels_per_step) * T * d);
  m.bc_u.resize(static_cast<size_t>(labels_per_step) * T * A);
  std::vector<int> label_envs(labels_per_step);
  std::vector<float> label_actions(static_cast<size_t>(labels_per_step) * A), label_hints(label_actions.size());
  const int R = c.teacher_ranking ? m.ranking.size : 0;
  std::vector<float> cand_actions(static_cast<size_t>(labels_per_step) * R * A), cand_scores(static_cast<size_t>(labels_per_step) * R);
  m.bc_cand_u.resize(static_cast<size_t>(labels_per_step) * T * R * A);
  m.bc_cand_p.resize(static_cast<size_t>(labels_per_step) * T * R);
  double teacher_seconds = 0;

  m.env->reset(iteration_seed(c.seed, m.iteration), m.raw_obs.data());
  for (int t = 0; t < T; ++t) {
    float* obs_t = &m.obs[static_cast<size_t>(t) * n * d];
    m.norm.update(m.raw_obs.data(), n);
    m.norm.normalize(m.raw_obs.data(), obs_t, n);
    m.forward(obs_t, n, mean.data(), &m.values[static_cast<size_t>(t) * n], K > 1 ? comp_means.data() : nullptr,
              K > 1 ? comp_logits.data() : nullptr);
    // The teacher labels the state the policy acts in, told (for PlannerConfig::hint_tolerance) what
    // the policy's mean would do there.
    if (labels_per_step > 0) {
      const auto t_teacher = Clock::now();
      for (int k = 0; k < labels_per_step; ++k) {
        label_envs[k] = (t * labels_per_step + k) % n;
        m.to_env_actions(&mean[static_cast<size_t>(label_envs[k]) * A], 1, &label_hints[static_cast<size_t>(k) * A]);
      }
      if (R == 0) {
        m.teacher(*m.env, label_envs.data(), labels_per_step, label_actions.data(), label_hints.data());
      } else {
        m.ranking.label(*m.env, label_envs.data(), labels_per_step, cand_actions.data(), cand_scores.data());
        for (int k = 0; k < labels_per_step; ++k) {
          const float* sc = &cand_scores[static_cast<size_t>(k) * R];
          const int best = static_cast<int>(std::max_element(sc, sc + R) - sc);  // the winner, as planner_action picks
          std::copy_n(&cand_actions[(static_cast<size_t>(k) * R + best) * A], A, &label_actions[static_cast<size_t>(k) * A]);
          m.to_unit_actions(&cand_actions[static_cast<size_t>(k) * R * A], R, &m.bc_cand_u[static_cast<size_t>(bc_rows + k) * R * A]);
          float* p = &m.bc_cand_p[static_cast<size_t>(bc_rows + k) * R];
          double z = 0;
          for (int r = 0; r < R; ++r) z += (p[r] = static_cast<float>(std::exp((sc[r] - sc[best]) / c.teacher_temperature)));
          for (int r = 0; r < R; ++r) p[r] = static_cast<float>(p[r] / z);
        }
      }
      for (int k = 0; k < labels_per_step; ++k, ++bc_rows) {
        const float* o = &m.raw_obs[static_cast<size_t>(label_envs[k]) * d];
        std::copy(o, o + d, &m.bc_raw_obs[static_cast<size_t>(bc_rows) * d]);
        m.to_unit_actions(&label_actions[static_cast<size_t>(k) * A], 1, &m.bc_u[static_cast<size_t>(bc_rows) * A]);
      }
      teacher_seconds += seconds_since(t_teacher);
    }

    float* act_t = &m.actions[static_cast<size_t>(t) * n * A];
    for (int i = 0; i < n && K == 1; ++i) {
      float logp = 0.0f;
      for (int j = 0; j < A; ++j) {
        const float eps = normal(m.rng);
        act_t[i * A + j] = mean[i * A + j] + std_dev[j] * eps;
        logp += -0.5f * eps * eps - log_std[j] - half_log_2pi;
      }
      m.logprobs[static_cast<size_t>(t) * n + i] = logp;
    }
    // Mixture: a component drawn by the gate's weights, then its Gaussian; the log-probability is
    // the mixture's (every component's density at the drawn action), as mixture_log_prob computes it.
    for (int i = 0; i < n && K > 1; ++i) {
      const float* lg = &comp_logits[static_cast<size_t>(i) * K];
      const float* mu = &comp_means[static_cast<size_t>(i) * K * A];
      const double top = *std::max_element(lg, lg + K);
      double z = 0;
      for (int k = 0; k < K; ++k) z += std::exp(lg[k] - top);
      double pick = uniform(m.rng) * z;
      int chosen = K - 1;
      for (int k = 0; k < K; ++k)
        if ((pick -= std::exp(lg[k] - top)) < 0) { chosen = k; break; }
      for (int j = 0; j < A; ++j) act_t[i * A + j] = mu[chosen * A + j] + std_dev[j] * normal(m.rng);
      for (int k = 0; k < K; ++k) {
        double lp = lg[k] - top - std::log(z);
        for (int j = 0; j < A; ++j) {
          const double e = (act_t[i * A + j] - mu[k * A + j]) / std_dev[j];
          lp += -0.5 * e * e - log_std[j] - half_log_2pi;
        }
        comp_logp[k] = lp;
      }
      const double best = *std::max_element(comp_logp.begin(), comp_logp.end());
      double s = 0;
      for (double lp : comp_logp) s += std::exp(lp - best);
      m.logprobs[static_cast<size_t>(t) * n + i] = static_cast<float>(best + std::log(s));
    }

    m.to_env_actions(act_t, n, m.env_actions.data());
    m.env->step(m.env_actions.data(), m.raw_obs.data(), m.infos.data());
    for (int i = 0; i < n; ++i) {
      const StepInfo& info = m.infos[i];
      const size_t k = static_cast<size_t>(t) * n + i;
      m.rewards[k] = info.reward;
      m.dones[k] = info.done ? 1.0f : 0.0f;
      ep_return[i] += info.reward;
      ep_length[i] += 1;
      st.invalid_actions += info.action_invalid ? 1 : 0;
      if (info.done) {
        st.episodes += 1;
        successes += info.success ? 1 : 0;
        sum_return += ep_return[i];
        sum_length += ep_length[i];
        ep_return[i] = 0.0;
        ep_length[i] = 0;
      }
    }
  }
  // Episodes still running at the end are cut here: bootstrap from the value of where they are.
  {
    std::vector<float> last_obs(static_cast<size_t>(n) * d);
    m.norm.normalize(m.raw_obs.data(), last_obs.data(), n);
    m.forward(last_obs.data(), n, mean.data(), m.last_values.data());
  }
  m.global_step += static_cast<int64_t>(n) * T;
  compute_gae(m.rewards.data(), m.values.data(), m.dones.data(), m.last_values.data(), T, n, c.gamma,
              c.gae_lambda, m.advantages.data(), m.returns.data());
  st.rollout_seconds = seconds_since(t_rollout);
  if (c.teacher_buffer > 0 && bc_rows > 0) m.aggregate(bc_rows);

  // ---- Update: minibatch epochs of the clipped objective.
  const auto t_update = Clock::now();
  const int64_t B = static_cast<int64_t>(n) * T;
  const torch::Tensor b_obs = as_tensor(m.obs.data(), {B, d});
  const torch::Tensor b_actions = as_tensor(m.actions.data(), {B, A});
  const torch::Tensor b_logprobs = as_tensor(m.logprobs.data(), {B});
  const torch::Tensor b_advantages = as_tensor(m.advantages.data(), {B});
  const torch::Tensor b_returns = as_tensor(m.returns.data(), {B});
  const torch::Tensor b_values = as_tensor(m.values.data(), {B});
  const int64_t mb_size = B / c.num_minibatches;
  std::vector<int64_t> order(B);
  std::iota(order.begin(), order.end(), 0);
  // Teacher labels, normalized with the statistics the rollout ended with: this iteration's, a share
  // per minibatch, or (aggregation) bc_batch rows drawn from every label kept so far.
  const bool aggregated = c.teacher_buffer > 0 && bc_rows > 0;
  const int64_t src_rows = aggregated ? m.agg_rows : bc_rows;
  const float* src_raw = aggregated ? m.agg_raw_obs.data() : m.bc_raw_obs.data();
  float* src_u = aggregated ? m.agg_u.data() : m.bc_u.data();
  std::vector<float> bc_obs(static_cast<size_t>(src_rows) * d);
  if (src_rows > 0) m.norm.normalize(src_raw, bc_obs.data(), static_cast<int>(src_rows));
  const torch::Tensor b_bc_obs = as_tensor(bc_obs.data(), {src_rows, d});
  const torch::Tensor b_bc_u = as_tensor(src_u, {src_rows, A});
  const torch::Tensor b_bc_cand_u = as_tensor(m.bc_cand_u.data(), {R > 0 ? bc_rows : 0, R, A});
  const torch::Tensor b_bc_cand_p = as_tensor(m.bc_cand_p.data(), {R > 0 ? bc_rows : 0, R});
  const int64_t bc_mb = !aggregated ? bc_rows / c.num_minibatches
                                    : std::min<int64_t>(src_rows, c.bc_batch > 0 ? c.bc_batch : c.teacher_labels / c.num_minibatches);
  std::vector<int64_t> bc_order(aggregated ? bc_mb * c.num_minibatches : bc_rows);
  std::iota(bc_order.begin(), bc_order.end(), 0);
  // Per epoch: a permutation of this iteration's labels, or fresh draws from the buffer.
  auto shuffle_labels = [&] {
    if (!aggregated) return std::shuffle(bc_order.begin(), bc_order.end(), m.rng);
    std::uniform_int_distribution<int64_t> pick(0, src_rows - 1);
    for (int64_t& k : bc_order) k = pick(m.rng);
  };
  // Squared error of the policy mean against the teacher (unit space) on the mb-th share of the labels.
  auto bc_loss = [&](int mb) {
    const torch::Tensor bidx = torch::from_blob(bc_order.data() + mb * bc_mb, {bc_mb}, torch::kInt64);
    const torch::Tensor obs = b_bc_obs.index_select(0, bidx), labels = b_bc_u.index_select(0, bidx);
    if (c.mixture == 1) return (m.agent->mean(obs) - labels).pow(2).sum(1).mean();
    const MixtureHeads h = m.agent->heads(obs);
    if (R == 0) return mixture_cloning_loss(labels, h.means, h.logits);
    return ranking_cloning_loss(b_bc_cand_u.index_select(0, bidx), b_bc_cand_p.index_select(0, bidx), h.means, h.logits);
  };
  double sum_bc = 0;
  double sum_pl = 0, sum_vl = 0, sum_kl = 0, sum_cf = 0, sum_ent = 0;
  int updates = 0;
  for (int epoch = 0; epoch < c.update_epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), m.rng);
    if (bc_mb > 0) shuffle_labels();
    double epoch_kl = 0;
    int epoch_updates = 0;
    for (int mb = 0; mb < c.num_minibatches; ++mb) {
      const torch::Tensor idx = torch::from_blob(order.data() + mb * mb_size, {mb_size}, torch::kInt64);
      const torch::Tensor mb_obs = b_obs.index_select(0, idx);
      torch::Tensor new_logprob, entropy;
      if (c.mixture == 1) {
        new_logprob = gaussian_log_prob(b_actions.index_select(0, idx), m.agent->mean(mb_obs), m.agent->log_std);
        entropy = gaussian_entropy(m.agent->log_std);
      } else {
        const MixtureHeads h = m.agent->heads(mb_obs);
        new_logprob = mixture_log_prob(b_actions.index_select(0, idx), h.means, h.logits, m.agent->log_std);
        entropy = -new_logprob.detach().mean();  // logged only (ent_coef is 0): a sample estimate
      }
      torch::Tensor mb_adv = b_advantages.index_select(0, idx);
      if (c.norm_adv) mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8);

      const SurrogateTerms pg = clipped_surrogate(new_logprob, b_logprobs.index_select(0, idx), mb_adv, c.clip_coef);
      const torch::Tensor new_value = m.agent->value(mb_obs);
      const torch::Tensor v_loss = value_loss(new_value, b_values.index_select(0, idx),
                                              b_returns.index_select(0, idx), c.clip_coef, c.clip_vloss);
      torch::Tensor loss = pg.loss - c.ent_coef * entropy + c.vf_coef * v_loss;
      if (bc_mb > 0) {  // behaviour cloning towards the teacher
        const torch::Tensor bc = bc_loss(mb);
        loss = loss + bc_weight * bc;
        sum_bc += bc.item<double>();
      }

      m.optimizer->zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(m.agent->parameters(), c.max_grad_norm);
      m.optimizer->step();

      sum_pl += pg.loss.item<double>();
      sum_vl += v_loss.item<double>();
      sum_ent += entropy.item<double>();
      sum_kl += pg.approx_kl;
      sum_cf += pg.clip_fraction;
      epoch_kl += pg.approx_kl;
      ++updates;
      ++epoch_updates;
    }
    if (c.target_kl > 0 && epoch_kl / epoch_updates > c.target_kl) break;
  }
  // Labels are expensive (the teacher plans for each): extra cloning-only passes use them more.
  for (int epoch = 0; bc_mb > 0 && epoch < c.bc_extra_epochs; ++epoch) {
    shuffle_labels();
    for (int mb = 0; mb < c.num_minibatches; ++mb) {
      m.optimizer->zero_grad();
      (bc_weight * bc_loss(mb)).backward();
      torch::nn::utils::clip_grad_norm_(m.agent->parameters(), c.max_grad_norm);
      m.optimizer->step();
    }
  }
  st.update_seconds = seconds_since(t_update);

  // Explained variance of the value predictions (how much of the return the critic accounts for).
  {
    double mr = 0, mdiff = 0;
    for (int64_t k = 0; k < B; ++k) mr += m.returns[k], mdiff += m.returns[k] - m.values[k];
    mr /= B, mdiff /= B;
    double vr = 0, vdiff = 0;
    for (int64_t k = 0; k < B; ++k) {
      vr += (m.returns[k] - mr) * (m.returns[k] - mr);
      const double e = m.returns[k] - m.values[k] - mdiff;
      vdiff += e * e;
    }
    st.explained_variance = vr > 0 ? 1.0 - vdiff / vr : 0.0;
  }

  m.iteration += 1;
  m.wall += st.rollout_seconds + st.update_seconds;
  st.iteration = m.iteration;
  st.steps = m.global_step;
  st.wall_seconds = m.wall;
  if (st.episodes > 0) {
    st.mean_return = sum_return / st.episodes;
    st.mean_length = sum_length / st.episodes;
  }
  // The paper's success ratio: of the episodes collected in this iteration, the share that reached
  // the target. Episodes cut by the rollout's end were collected too and had not (yet) succeeded;
  // leaving them out would count only the quick successes.
  int cut = 0;
  for (int i = 0; i < n; ++i) cut += ep_length[i] > 0 ? 1 : 0;
  if (st.episodes + cut > 0) st.success_ratio = static_cast<double>(successes) / (st.episodes + cut);
  st.policy_loss = sum_pl / updates;
  st.value_loss = sum_vl / updates;
  st.entropy = sum_ent / updates;
  st.approx_kl = sum_kl / updates;
  st.clip_fraction = sum_cf / updates;
  st.bc_loss = bc_mb > 0 ? sum_bc / updates : 0.0;
  st.bc_weight = bc_weight;
  st.teacher_seconds = teacher_seconds;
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
  w.components = m.cfg.mixture;
  if (w.components > 1) w.gate = dense(m.agent->actor_gate);
  // Fold the action affine into the output layer (every component's rows): the exported graph
  // outputs env actions.
  onnx_policy::DenseLayer& out = w.layers.back();
  for (int r = 0; r < out.out; ++r) {
    const int j = r % Impl::A;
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
  if (m.cfg.teacher_buffer > 0) {  // the aggregated labels are state too: a resume must see the same ones
    archive.write("agg_raw_obs", as_tensor(const_cast<float*>(m.agg_raw_obs.data()), {m.agg_rows, m.d}).clone());
    archive.write("agg_u", as_tensor(const_cast<float*>(m.agg_u.data()), {m.agg_rows, Impl::A}).clone());
    archive.write("agg_next", torch::tensor(m.agg_next));
  }
  // Write then rename (io::write_file_atomic), so an interrupted save never leaves a half checkpoint behind.
  std::ostringstream bytes;
  archive.save_to(bytes);
  io::write_file_atomic(path, bytes.str());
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
    if (m.cfg.teacher_buffer > 0) {
      const torch::Tensor o = read(archive, "agg_raw_obs").contiguous(), u = read(archive, "agg_u").contiguous();
      m.agg_rows = o.size(0);
      if (o.dim() != 2 || o.size(1) != m.d || u.size(0) != m.agg_rows || m.agg_rows > m.cfg.teacher_buffer)
        throw std::runtime_error("checkpoint " + path + ": teacher buffer does not match the config");
      std::copy_n(o.data_ptr<float>(), o.numel(), m.agg_raw_obs.data());
      std::copy_n(u.data_ptr<float>(), u.numel(), m.agg_u.data());
      t = read(archive, "agg_next");
      m.agg_next = t.item<int64_t>();
    }
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint " + path + " is unreadable: " + e.what_without_backtrace());
  }
}

void Trainer::init_from(const std::string& path) {
  Impl& m = *impl_;
  const PpoConfig saved = checkpoint_config(path);
  if (saved.hidden != m.cfg.hidden || saved.mixture != m.cfg.mixture || saved.activation != m.cfg.activation)
    throw std::runtime_error("--init " + path + ": its network (hidden " + std::to_string(saved.hidden) + ", mixture " +
                             std::to_string(saved.mixture) + ", " + saved.activation + ") differs from this config's");
  try {
    torch::serialize::InputArchive archive, model;
    archive.load_from(path);
    read_norm(archive, m.norm, path);
    // Loading copies values only (Tensor::set_): a scheduled log-std stays unlearned, and final_std
    // overwrites the other run's value at the next iteration.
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
