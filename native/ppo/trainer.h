#pragma once
// PPO trainer (CleanRL's ppo_continuous_action.py structure): each iteration restarts the
// envs from a seed derived from (seed, iteration), collects rollout_steps x num_envs steps
// with the Gaussian policy, computes GAE, and runs minibatch epochs of the clipped objective.
// libtorch stays inside trainer.cpp (pimpl).
//
// Across ranks (a Communicator of world size W > 1) the run is the same algorithm on the same
// num_envs: rank r steps envs [r*num_envs/W, (r+1)*num_envs/W) of the one-process run, seeded as
// those envs would be; every rank draws the whole batch's action noise and shuffles (one rng, the
// same everywhere) and keeps its share; the normalizer merges every rank's step batch; a
// minibatch is the one-process minibatch, its advantages normalized over all of it (advantages are
// gathered once per update), each rank taking the gradient of its rows' share of the mean loss
// and the shares summed (one all-reduce) before every optimizer step; episode counts (hence the
// curriculum's level) are summed. So every rank holds the same weights, normalizer, rng and level,
// and a run matches the one-process run up to float rounding (sums in another order).
#include <cstdint>
#include <memory>
#include <string>

#include "native/onnx/policy_weights.h"
#include "native/tasks/batch_env.h"
#include "native/ppo/distributed.h"
#include "native/ppo/ppo_config.h"
#include "native/ppo/running_norm.h"

namespace mmrl::ppo {

using tasks::BatchEnv;

struct IterationStats {
  int iteration = 0;            // 1-based count of finished iterations
  int64_t steps = 0;            // env steps so far
  double wall_seconds = 0;      // training time so far (rollout + update; evaluation excluded)
  double rollout_seconds = 0, update_seconds = 0;  // this iteration
  int episodes = 0;             // episodes that ended inside this iteration's rollout
  double mean_return = 0, success_ratio = 0, mean_length = 0;
  double policy_loss = 0, value_loss = 0, entropy = 0, approx_kl = 0, clip_fraction = 0;
  double explained_variance = 0, learning_rate = 0;
  int level = 0;                // curriculum level (obstacles)
  int invalid_actions = 0;
  double bc_loss = 0, bc_weight = 0;  // teacher term (0 without a teacher or after its phase)
  double teacher_seconds = 0;         // of rollout_seconds, spent labelling
};

class Trainer {
 public:
  // With a communicator of world size W > 1, env holds this rank's num_envs / W envs.
  Trainer(const PpoConfig& config, std::unique_ptr<BatchEnv> env, std::shared_ptr<Communicator> comm = nullptr);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  bool finished() const;         // reached total_steps
  IterationStats iterate();      // one rollout + update (its statistics cover every rank's envs)
  // Across ranks: every rank takes rank 0's state (weights, optimizer, normalizer, rng, counters,
  // level), e.g. after rank 0 alone loaded a checkpoint. Collective; the first iterate() calls it
  // when it was not called before. No-op in one process.
  void synchronize();

  // Deterministic policy: action mean for raw observations (normalized with the current stats).
  void act_mean(const float* obs, int n, float* actions) const;
  onnx_policy::PolicyWeights policy_weights() const;  // metadata left for the caller

  // Checkpoint: weights, optimizer, normalizer, sampling RNG, counters, curriculum level, config.
  void save_checkpoint(const std::string& path) const;
  void load_checkpoint(const std::string& path);      // config must match (except total_steps)
  static PpoConfig checkpoint_config(const std::string& path);
  // Fine-tuning: starts from another run's policy (weights, observation normalizer, curriculum level);
  // optimizer, schedules and rng start fresh under this run's config. Same network shape needed.
  void init_from(const std::string& path);

  const PpoConfig& config() const;
  int iteration() const;
  int64_t global_step() const;
  double wall_seconds() const;
  const RunningNorm& obs_norm() const;
  BatchEnv& env();
  // Every trainable number, flattened (tests compare runs exactly).
  std::vector<float> flat_parameters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Seed of iteration k's episodes (splitmix of seed and k).
uint64_t iteration_seed(uint64_t seed, int iteration);

// Envs each of world_size ranks steps: num_envs / world_size (throws unless it divides).
int rank_envs(const PpoConfig& config, int world_size);

}  // namespace mmrl::ppo
