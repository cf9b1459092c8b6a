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
void read_norm(torch::serialize::InputArchive& archive, RunningNorm& norm, const std::string& source) {
  RunningNorm saved = norm;
  saved.mean = tensor_doubles(read(archive, "obs_mean"));
  saved.var = tensor_doubles(read(archive, "obs_var"));
  saved.count = tensor_doubles(read(archive, "obs_count")).at(0);
  if (saved.dims() != norm.dims()) throw std::runtime_error(source + ": observation size differs");
  norm = saved;
}

}  // namespace

uint64_t iteration_seed(uint64_t seed, int iteration) {
  uint64_t state = seed + 0x9e3779b97f4a7c15ull * static_cast<uint64_t>(iteration);
  return rng::splitmix64(state);
}

int rank_envs(const PpoConfig& config, int world_size) {
  if (world_size < 1 || config.num_envs % world_size != 0)
    throw std::runtime_error("num_envs " + std::to_string(config.num_envs) + " does not split over " +
                             std::to_string(world_size) + " ranks (it must be a multiple of the world size)");
  return config.num_envs / world_size;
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
  std::vector<int64_t> row_ids;  // across ranks: each row's index among all ranks' labels (t * per_step + k)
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

  // Across ranks (null in one process): this rank's envs are offset..offset+n of n_all.
  std::shared_ptr<Communicator> comm;
  int world = 1, rank = 0, n_all = 0, offset = 0;
  bool synced = false;
  std::vector<float> all_advantages, flat_grads;  // all ranks' advantages (t * n_all + env); gradient message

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

  // The teacher labels a rotating set of `per_step` envs (of all ranks') in the state the policy acts
  // in at step t (teacher_labels spread over the rollout), told what the policy's mean would do there.
  // Each rank labels the ones among them it steps.
  void label_states(int t, int per_step, const float* mean) {
    std::vector<int> envs;
    std::vector<int64_t> ids;
    for (int k = 0; k < per_step; ++k) {
      const int g = (t * per_step + k) % n_all;
      if (g < offset || g >= offset + n) continue;
      envs.push_back(g - offset);
      ids.push_back(static_cast<int64_t>(t) * per_step + k);
    }
    const int count = static_cast<int>(envs.size());
    if (count == 0) return;
    std::vector<float> students(static_cast<size_t>(count) * A), actions(students.size());
    for (int k = 0; k < count; ++k)
      to_env_actions(&mean[static_cast<size_t>(envs[k]) * A], 1, &students[static_cast<size_t>(k) * A]);
    teacher(*env, envs.data(), count, actions.data(), students.data());
    for (int k = 0; k < count; ++k, ++labels.rows) {
      const float* o = &raw_obs[static_cast<size_t>(envs[k]) * d];
      std::copy(o, o + d, &labels.raw_obs[static_cast<size_t>(labels.rows) * d]);
      to_unit_actions(&actions[static_cast<size_t>(k) * A], 1, &labels.u[static_cast<size_t>(labels.rows) * A]);
      labels.row_ids[static_cast<size_t>(labels.rows)] = ids[k];
    }
  }

  // The normalizer sees every rank's observations of this step: each rank's batch moments, merged
  // in rank order (the same bits on every rank).
  void update_norm() {
    if (!comm) {
      norm.update(raw_obs.data(), n);
      return;
    }
    std::vector<double> mine(2 * static_cast<size_t>(d)), all(mine.size() * world);
    RunningNorm::moments(raw_obs.data(), n, d, mine.data(), mine.data() + d);
    comm->all_gather(mine.data(), static_cast<int64_t>(mine.size()), all.data());
    for (int r = 0; r < world; ++r) norm.merge(&all[mine.size() * r], &all[mine.size() * r + d], n);
  }

  // Sums this iteration's episode counts over the ranks (the curriculum promotes on them).
  void reduce(RolloutStats& rs) const {
    if (!comm) return;
    double v[6] = {double(rs.episodes), double(rs.successes), double(rs.invalid_actions), double(rs.cut),
                   rs.sum_return, rs.sum_length};
    comm->all_reduce_sum(v, 6);
    rs.episodes = static_cast<int>(v[0]), rs.successes = static_cast<int>(v[1]);
    rs.invalid_actions = static_cast<int>(v[2]), rs.cut = static_cast<int>(v[3]);
    rs.sum_return = v[4], rs.sum_length = v[5];
  }

  // Every rank's advantages, in the one-process layout (t * n_all + env).
  void gather_advantages() {
    const size_t mine = static_cast<size_t>(T) * n;
    std::vector<float> parts(mine * world);
    comm->all_gather(buf.advantages.data(), static_cast<int64_t>(mine), parts.data());
    all_advantages.resize(mine * world);
    for (int r = 0; r < world; ++r)
      for (int t = 0; t < T; ++t)
        std::copy_n(&parts[r * mine + static_cast<size_t>(t) * n], n,
                    &all_advantages[static_cast<size_t>(t) * n_all + static_cast<size_t>(r) * n]);
  }

  // Sums the ranks' gradients (each that of its rows' share of the minibatch's mean loss, so the sum
  // is the whole minibatch's) with `extra` numbers riding along, in one all-reduce.
  void reduce_gradients(std::vector<float>& extra) {
    auto params = agent->parameters();
    flat_grads.clear();
    for (auto& p : params) {
      if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
      const torch::Tensor g = p.grad().contiguous();
      flat_grads.insert(flat_grads.end(), g.data_ptr<float>(), g.data_ptr<float>() + g.numel());
    }
    flat_grads.insert(flat_grads.end(), extra.begin(), extra.end());
    comm->all_reduce_sum(flat_grads.data(), static_cast<int64_t>(flat_grads.size()));
    size_t at = 0;
    torch::NoGradGuard no_grad;
    for (const auto& p : params) {
      torch::Tensor g = p.grad();
      g.copy_(torch::from_blob(&flat_grads[at], g.sizes(), torch::kFloat32));
      at += static_cast<size_t>(g.numel());
    }
    std::copy(flat_grads.begin() + static_cast<std::ptrdiff_t>(at), flat_grads.end(), extra.begin());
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
    // The noise of all ranks' envs, in order (one stream everywhere); this rank keeps its envs'.
    for (int g = 0; g < n_all; ++g) {
      const bool mine = g >= offset && g < offset + n;
      const int i = g - offset;
      float logp = 0.0f;
      for (int j = 0; j < A; ++j) {
        const float eps = normal(this->rng);
        if (!mine) continue;
        act[i * A + j] = mean[i * A + j] + std_dev[j] * eps;
        logp += -0.5f * eps * eps - log_std[j] - half_log_2pi;
      }
      if (mine) logprob[i] = logp;
    }
  }

  // CleanRL's rollout phase: T steps of every env with the sampling policy, then the values to
  // bootstrap the episodes the rollout cuts. Teacher labels are gathered on the way.
  RolloutStats collect_rollout(double bc_w) {
    RolloutStats rs;
    const int per_step = bc_w > 0 ? std::min(n_all, (cfg.teacher_labels + T - 1) / T) : 0;
    labels.rows = 0;
    labels.raw_obs.resize(static_cast<size_t>(per_step) * T * d);
    labels.u.resize(static_cast<size_t>(per_step) * T * A);
    labels.row_ids.resize(static_cast<size_t>(per_step) * T);
    std::vector<float> mean(static_cast<size_t>(n) * A);
    std::vector<double> ep_return(n, 0.0);
    std::vector<int> ep_length(n, 0);
    mmrl::rng::Normal normal;

    // This rank's envs are seeded as envs offset.. of the one-process batch (env i: seed + i).
    env->reset(iteration_seed(cfg.seed, iteration) + static_cast<uint64_t>(offset), raw_obs.data());
    for (int t = 0; t < T; ++t) {
      const size_t row = static_cast<size_t>(t) * n;
      float* obs_t = &buf.obs[row * d];
      update_norm();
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
    global_step += static_cast<int64_t>(n_all) * T;
    return rs;
  }

  // CleanRL's update phase: epochs of shuffled minibatches of the clipped objective, plus the
  // teacher's cloning term (weight bc_w) on a share of its labels per minibatch. Across ranks the
  // shuffles run over all ranks' samples (and labels); each rank takes the rows it holds.
  UpdateStats update(double bc_w) {
    const int64_t B = static_cast<int64_t>(n) * T, B_all = static_cast<int64_t>(n_all) * T;
    const torch::Tensor b_obs = as_tensor(buf.obs.data(), {B, d});
    const torch::Tensor b_actions = as_tensor(buf.actions.data(), {B, A});
    const torch::Tensor b_logprobs = as_tensor(buf.logprobs.data(), {B});
    const torch::Tensor b_advantages = as_tensor(buf.advantages.data(), {B});
    const torch::Tensor b_returns = as_tensor(buf.returns.data(), {B});
    const torch::Tensor b_values = as_tensor(buf.values.data(), {B});
    if (comm) gather_advantages();
    const torch::Tensor all_adv = comm ? as_tensor(all_advantages.data(), {B_all}) : b_advantages;
    const int64_t mb_size = B_all / cfg.num_minibatches;
    std::vector<int64_t> order(B_all);
    std::iota(order.begin(), order.end(), 0);
    // Teacher labels, normalized with the statistics the rollout ended with.
    std::vector<float> bc_obs(static_cast<size_t>(labels.rows) * d);
    if (labels.rows > 0) norm.normalize(labels.raw_obs.data(), bc_obs.data(), labels.rows);
    const torch::Tensor b_bc_obs = as_tensor(bc_obs.data(), {labels.rows, d});
    const torch::Tensor b_bc_u = as_tensor(labels.u.data(), {labels.rows, A});
    const int64_t bc_all = static_cast<int64_t>(labels.row_ids.size());  // all ranks' labels
    const int64_t bc_mb = bc_w > 0 ? bc_all / cfg.num_minibatches : 0;
    std::vector<int64_t> bc_order(bc_all);
    std::iota(bc_order.begin(), bc_order.end(), 0);
    std::vector<int64_t> bc_local(bc_all, -1);  // label id -> this rank's row (-1: another rank's)
    for (int r = 0; r < labels.rows; ++r) bc_local[static_cast<size_t>(labels.row_ids[r])] = r;

    UpdateStats us;
    int updates = 0;
    std::vector<int64_t> rows, bc_rows;
    for (int epoch = 0; epoch < cfg.update_epochs; ++epoch) {
      std::shuffle(order.begin(), order.end(), rng);
      if (bc_mb > 0) std::shuffle(bc_order.begin(), bc_order.end(), rng);
      double epoch_kl = 0;
      int epoch_updates = 0;
      for (int mb = 0; mb < cfg.num_minibatches; ++mb) {
        int64_t* picked = order.data() + mb * mb_size;
        int64_t* bc_picked = bc_order.data() + mb * bc_mb;
        if (comm) {  // this rank's rows among the minibatch's (sample k = t * n_all + env)
          rows.clear(), bc_rows.clear();
          for (int64_t q = 0; q < mb_size; ++q) {
            const int64_t t = picked[q] / n_all, g = picked[q] % n_all;
            if (g >= offset && g < offset + n) rows.push_back(t * n + g - offset);
          }
          for (int64_t q = 0; q < bc_mb; ++q)
            if (bc_local[static_cast<size_t>(bc_picked[q])] >= 0) bc_rows.push_back(bc_local[static_cast<size_t>(bc_picked[q])]);
        }
        const int64_t mine = comm ? static_cast<int64_t>(rows.size()) : mb_size;
        const int64_t bc_mine = comm ? static_cast<int64_t>(bc_rows.size()) : bc_mb;
        SurrogateTerms pg;
        torch::Tensor entropy, v_loss, bc, loss;
        if (mine > 0) {  // (the graph is built in CleanRL's order: autograd sums in the order it meets terms)
          const torch::Tensor idx = torch::from_blob(comm ? rows.data() : picked, {mine}, torch::kInt64);
          const torch::Tensor mb_obs = b_obs.index_select(0, idx);
          const torch::Tensor new_logprob =
              gaussian_log_prob(b_actions.index_select(0, idx), agent->mean(mb_obs), agent->log_std);
          entropy = gaussian_entropy(agent->log_std);
          torch::Tensor mb_adv = b_advantages.index_select(0, idx);
          if (cfg.norm_adv) {  // over the whole minibatch, whichever rank holds its rows
            const torch::Tensor all_mb_adv =
                comm ? all_adv.index_select(0, torch::from_blob(picked, {mb_size}, torch::kInt64))
                     : mb_adv;
            mb_adv = (mb_adv - all_mb_adv.mean()) / (all_mb_adv.std() + 1e-8);
          }
          pg = clipped_surrogate(new_logprob, b_logprobs.index_select(0, idx), mb_adv, cfg.clip_coef);
          v_loss = value_loss(agent->value(mb_obs), b_values.index_select(0, idx), b_returns.index_select(0, idx),
                              cfg.clip_coef, cfg.clip_vloss);
          loss = pg.loss - cfg.ent_coef * entropy + cfg.vf_coef * v_loss;
          if (comm) loss = loss * (static_cast<double>(mine) / mb_size);  // this rank's share of the mean
        }
        if (bc_mine > 0) {
          const torch::Tensor bidx =
              torch::from_blob(comm ? bc_rows.data() : bc_picked, {bc_mine}, torch::kInt64);
          bc = cloning_loss(agent->mean(b_bc_obs.index_select(0, bidx)), b_bc_u.index_select(0, bidx));
          const torch::Tensor term = comm ? bc_w * (static_cast<double>(bc_mine) / bc_mb) * bc : bc_w * bc;
          loss = loss.defined() ? loss + term : term;
        }

        const double entropy_value = (entropy.defined() ? entropy : gaussian_entropy(agent->log_std)).item<double>();
        optimizer->zero_grad();
        if (loss.defined()) loss.backward();
        // This minibatch's statistics: this rank's share (summed over the ranks with the gradients).
        const double share = static_cast<double>(mine) / mb_size;
        std::vector<float> stats = {
            float(mine > 0 ? pg.loss.item<double>() * share : 0.0), float(mine > 0 ? v_loss.item<double>() * share : 0.0),
            float(pg.approx_kl * share), float(pg.clip_fraction * share),
            float(bc_mine > 0 ? bc.item<double>() * bc_mine / std::max<int64_t>(bc_mb, 1) : 0.0)};
        if (comm) reduce_gradients(stats);
        torch::nn::utils::clip_grad_norm_(agent->parameters(), cfg.max_grad_norm);
        optimizer->step();

        if (comm) {
          us.policy_loss += stats[0], us.value_loss += stats[1], us.approx_kl += stats[2];
          us.clip_fraction += stats[3], us.bc_loss += stats[4];
          epoch_kl += stats[2];
        } else {
          us.policy_loss += pg.loss.item<double>();
          us.value_loss += v_loss.item<double>();
          us.approx_kl += pg.approx_kl;
          us.clip_fraction += pg.clip_fraction;
          if (bc_mb > 0) us.bc_loss += bc.item<double>();
          epoch_kl += pg.approx_kl;
        }
        us.entropy += entropy_value;
        ++updates;
        ++epoch_updates;
      }
      if (cfg.target_kl > 0 && epoch_kl / epoch_updates > cfg.target_kl) break;
    }
    for (double* v : {&us.policy_loss, &us.value_loss, &us.entropy, &us.approx_kl, &us.clip_fraction, &us.bc_loss})
      *v /= updates;
    return us;
  }

  // How much of the return the critic accounts for: 1 - Var(returns - values) / Var(returns),
  // over every rank's samples.
  double explained_variance() const {
    const size_t B = buf.returns.size();
    double mr = 0, mdiff = 0;
    for (size_t k = 0; k < B; ++k) mr += buf.returns[k], mdiff += buf.returns[k] - buf.values[k];
    double sums[2] = {mr, mdiff};
    if (comm) comm->all_reduce_sum(sums, 2);
    const double B_all = static_cast<double>(B) * world;
    mr = sums[0] / B_all, mdiff = sums[1] / B_all;
    double vr = 0, vdiff = 0;
    for (size_t k = 0; k < B; ++k) {
      vr += (buf.returns[k] - mr) * (buf.returns[k] - mr);
      const double e = buf.returns[k] - buf.values[k] - mdiff;
      vdiff += e * e;
    }
    double vars[2] = {vr, vdiff};
    if (comm) comm->all_reduce_sum(vars, 2);
    return vars[0] > 0 ? 1.0 - vars[1] / vars[0] : 0.0;
  }

  // Everything a checkpoint holds, and the way back (`source` names it in errors).
  void write_state(torch::serialize::OutputArchive& archive) const;
  void read_state(torch::serialize::InputArchive& archive, const std::string& source);
};

Trainer::Trainer(const PpoConfig& config, std::unique_ptr<BatchEnv> env, std::shared_ptr<Communicator> comm)
    : impl_(std::make_unique<Impl>()) {
  validate(config);
  if (!env) throw std::invalid_argument("Trainer: no environment");
  if (comm && comm->world_size() == 1) comm.reset();  // one rank: the one-process trainer
  const int world = comm ? comm->world_size() : 1;
  const int want = comm ? rank_envs(config, world) : config.num_envs;
  if (env->size() != want)
    throw std::invalid_argument("Trainer: env batch has " + std::to_string(env->size()) + " envs, config says " +
                                std::to_string(config.num_envs) + (comm ? " over " + std::to_string(world) + " ranks" : ""));
  Impl& m = *impl_;
  m.cfg = config;
  m.env = std::move(env);
  m.n = m.env->size();
  m.comm = std::move(comm);
  m.world = world;
  m.rank = m.comm ? m.comm->rank() : 0;
  m.n_all = m.n * world;
  m.offset = m.rank * m.n;
  m.d = m.env->observation_size();
  m.T = config.rollout_steps;
  torch::set_num_threads(config.torch_threads);
  torch::manual_seed(config.seed);
  std::optional<GridShape> grid;
  if (config.encoder == "conv") grid = sensor_grid(m.env->observation_layout_json());
  m.agent = Agent(m.d, Impl::A, config.hidden, config.activation, config.init_log_std, grid);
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

void Trainer::synchronize() {
  Impl& m = *impl_;
  if (!m.comm) return;
  std::string bytes;
  if (m.rank == 0) {
    torch::serialize::OutputArchive archive;
    m.write_state(archive);
    std::ostringstream out;
    archive.save_to(out);
    bytes = out.str();
  }
  m.comm->broadcast(bytes);
  if (m.rank != 0) {
    try {
      torch::serialize::InputArchive archive;
      std::istringstream in(bytes);
      archive.load_from(in);
      m.read_state(archive, "rank 0's state");
    } catch (const c10::Error& e) {
      throw std::runtime_error("rank 0's state is unreadable: " + std::string(e.what_without_backtrace()));
    }
  }
  m.synced = true;
}

IterationStats Trainer::iterate() {
  Impl& m = *impl_;
  if (m.comm && !m.synced) synchronize();
  IterationStats st;
  st.learning_rate = m.anneal_learning_rate();
  st.bc_weight = m.bc_weight();

  const auto t_rollout = Clock::now();
  RolloutStats rs = m.collect_rollout(st.bc_weight);
  m.reduce(rs);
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
  auto floats = [](const torch::Tensor& t) {
    const torch::Tensor c = t.contiguous();
    return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  };
  auto dense = [&](const torch::nn::Linear& layer) {
    onnx_policy::DenseLayer dl;
    dl.out = static_cast<int>(layer->weight.size(0));
    dl.in = static_cast<int>(layer->weight.size(1));
    dl.weight = floats(layer->weight);
    dl.bias = floats(layer->bias);
    return dl;
  };
  if (m.agent->actor_grid) {
    const GridEncoderImpl& encoder = *m.agent->actor_grid;
    w.grid.begin = encoder.grid.begin;
    w.grid.planes = encoder.grid.planes;
    w.grid.cells = encoder.grid.cells;
    for (const torch::nn::Conv2d& conv : {encoder.conv1, encoder.conv2}) {
      onnx_policy::ConvLayer cl;
      cl.out = static_cast<int>(conv->weight.size(0));
      cl.in = static_cast<int>(conv->weight.size(1));
      cl.kernel = static_cast<int>(conv->weight.size(2));
      cl.weight = floats(conv->weight);
      cl.bias = floats(conv->bias);
      w.grid.convs.push_back(std::move(cl));
    }
  }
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

void Trainer::Impl::write_state(torch::serialize::OutputArchive& archive) const {
  torch::serialize::OutputArchive model, optim;
  agent->save(model);
  optimizer->save(optim);
  archive.write("model", model);
  archive.write("optimizer", optim);
  archive.write("obs_mean", doubles_tensor(norm.mean));
  archive.write("obs_var", doubles_tensor(norm.var));
  archive.write("obs_count", doubles_tensor({norm.count}));
  std::ostringstream rng_text;
  rng_text << rng;
  archive.write("rng", bytes_tensor(rng_text.str()));
  archive.write("config", bytes_tensor(to_json(cfg)));
  archive.write("iteration", torch::tensor(static_cast<int64_t>(iteration)));
  archive.write("global_step", torch::tensor(global_step));
  archive.write("wall_seconds", doubles_tensor({wall}));
  archive.write("level", torch::tensor(static_cast<int64_t>(env->level())));
  if (world > 1) archive.write("world_size", torch::tensor(static_cast<int64_t>(world)));  // absent: one process
}

void Trainer::save_checkpoint(const std::string& path) const {
  torch::serialize::OutputArchive archive;
  impl_->write_state(archive);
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

void Trainer::Impl::read_state(torch::serialize::InputArchive& archive, const std::string& source) {
  torch::serialize::InputArchive model, optim;
  torch::Tensor t;
  t = read(archive, "config");
  PpoConfig saved = config_from_json(tensor_bytes(t));
  saved.total_steps = cfg.total_steps;  // a resume may extend the run
  saved.checkpoint_every = cfg.checkpoint_every;
  if (to_json(saved) != to_json(cfg))
    throw std::runtime_error(source + " was trained with a different config:\n" + to_json(saved));
  archive.read("model", model);
  agent->load(model);
  archive.read("optimizer", optim);
  optimizer->load(optim);
  read_norm(archive, norm, source);
  t = read(archive, "rng");
  std::istringstream rng_text(tensor_bytes(t));
  rng_text >> rng;
  t = read(archive, "iteration");
  iteration = static_cast<int>(t.item<int64_t>());
  t = read(archive, "global_step");
  global_step = t.item<int64_t>();
  t = read(archive, "wall_seconds");
  wall = tensor_doubles(t).at(0);
  t = read(archive, "level");
  env->set_level(static_cast<int>(t.item<int64_t>()));
}

void Trainer::load_checkpoint(const std::string& path) {
  Impl& m = *impl_;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    m.read_state(archive, "checkpoint " + path);
    torch::Tensor w;
    const int saved_world = archive.try_read("world_size", w) ? static_cast<int>(w.item<int64_t>()) : 1;
    if (saved_world != m.world)
      std::fprintf(stderr, "note: %s was written by %d rank(s), this run has %d: it continues, but not bit for bit as %d would\n",
                   path.c_str(), saved_world, m.world, saved_world);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint " + path + " is unreadable: " + e.what_without_backtrace());
  }
}

void Trainer::init_from(const std::string& path) {
  Impl& m = *impl_;
  const PpoConfig saved = checkpoint_config(path);
  if (saved.hidden != m.cfg.hidden || saved.activation != m.cfg.activation || saved.encoder != m.cfg.encoder)
    throw std::runtime_error("--init " + path + ": its network (hidden " + std::to_string(saved.hidden) + ", " +
                             saved.activation + ", encoder " + saved.encoder + ") differs from this config's");
  try {
    torch::serialize::InputArchive archive, model;
    archive.load_from(path);
    read_norm(archive, m.norm, "checkpoint " + path);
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
