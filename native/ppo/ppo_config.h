#pragma once
// Every knob of the trainer. Defaults are the ones that work out of the box on the plane task;
// configs/plane.json holds the same values, and `--set key=value` overrides any of them.
#include <cstdint>
#include <string>

#include "native/tasks/task_env.h"

namespace mmrl::ppo {

// Upper bounds of the numeric keys and options: a thread count or a run length beyond them is refused.
constexpr int kMaxThreads = 64;
constexpr int64_t kMaxTotalSteps = 10'000'000'000;

struct PpoConfig {
  // Task and run.
  std::string env = "plane";
  int64_t total_steps = 100000;  // env steps (all envs together)
  uint64_t seed = 1;
  int threads = 2;               // worker threads of the teacher's labelling (std::thread)
  // torch::set_num_threads. 1: with 2 and the other core busy (a build beside the run), every small op
  // waits at an OpenMP barrier for a descheduled thread: 40x slower training measured (docs/RELIABILITY.md).
  int torch_threads = 1;
  int num_envs = 64;
  int rollout_steps = 32;        // per env per iteration; every iteration starts fresh episodes

  // Networks: two hidden layers each (paper), Gaussian head with state-independent log-std.
  int hidden = 128;
  std::string activation = "tanh";  // "tanh" or "relu"
  // How actor and critic read the observation: "mlp" = the whole vector into the dense layers;
  // "conv" = the obstacle sensor through two 3x3 convolutions first (native/ppo/grid_encoder.h).
  std::string encoder = "mlp";
  float init_log_std = -0.5f;
  float obs_clip = 10.0f;        // normalized observations are clipped to +-obs_clip (0: off)

  // PPO (CleanRL ppo_continuous_action names).
  float learning_rate = 1e-3f;
  bool anneal_lr = true;
  float gamma = 0.97f;
  float gae_lambda = 0.95f;
  int update_epochs = 5;
  int num_minibatches = 4;
  float clip_coef = 0.2f;
  bool clip_vloss = false;
  float ent_coef = 0.0f;
  float vf_coef = 0.5f;
  float max_grad_norm = 0.5f;
  bool norm_adv = true;
  float target_kl = 0.0f;        // > 0: stop the epochs of an iteration once approx-KL exceeds it

  // Evaluation (deterministic mean policy on fixed episodes).
  int eval_episodes = 100;
  uint64_t eval_seed = 1000003;
  int checkpoint_every = 1;      // iterations between checkpoints (0 = only at the end)

  // Obstacle task switches (the paper's ablations: --no-hit-reward, --no-curriculum).
  bool hit_reward = true;
  bool curriculum = true;
  // The obstacle scene (ObstacleFieldConfig; docs/OBSTACLES.md): the default is the task's scene. Other values
  // are for experiments on sparser, denser or faster scenes; a policy is evaluated in the scene it trained in.
  int obstacle_count = 100;
  float obstacle_arena = 16.0f;      // side of the square arena, metres
  float obstacle_max_speed = 0.8f;   // m/s at level 10
  // Seconds ahead of the sensor's predicted planes (SensorConfig::lookahead); [] = the paper's sensor of the
  // discs now only (98 observed values). A policy's observation layout names them.
  std::vector<float> sensor_lookahead = {0.5f, 1.0f, 1.5f};
  // Reward terms beyond the paper's, both tasks (shared/env/motion_terms.h; 0 = off). Keys by their own names:
  // transition_penalty, yaw_rate_penalty, yaw_rate_limit, arrival_speed_penalty.
  MotionTerms terms;

  // Teacher (beyond the paper): "" = none, "planner" = the look-ahead planner labels
  // teacher_labels states per iteration and a behaviour-cloning term, weight bc_coef fading
  // linearly to 0 at bc_steps env steps, pulls the policy mean towards its actions.
  std::string teacher;
  int teacher_labels = 1024;
  float bc_coef = 1.0f;
  int64_t bc_steps = 1000000;
  float teacher_momentum = 0.0f;  // planner: bonus for keeping the current heading (PlannerConfig::momentum)
};

std::string to_json(const PpoConfig& c);                 // pretty JSON
PpoConfig config_from_json(const std::string& text);     // unknown keys or wrong types throw
PpoConfig load_config(const std::string& path);
// "key=value": value parsed as the key's type; unknown key throws naming the known ones.
void apply_override(PpoConfig& c, const std::string& assignment);
int64_t batch_size(const PpoConfig& c);                  // num_envs * rollout_steps
void validate(const PpoConfig& c);                       // throws on nonsense (zero envs, ...)
// The task switches and the obstacle scene the config asks for (make_task_batch's options).
tasks::TaskOptions task_options(const PpoConfig& c);

}  // namespace mmrl::ppo
