#include "native/tasks/task_env.h"

#include <algorithm>
#include <stdexcept>

#include "shared/env/action_codec.h"
#include "shared/env/obstacle_env.h"
#include "shared/env/plane_env.h"
#include "shared/env/vec_env.h"

namespace mmrl::tasks {
namespace {

class VecBatch : public BatchEnv {
 public:
  VecBatch(EnvMaker make, const SearchIndex& index, int n) : make_(std::move(make)), index_(&index), n_(n) {
    if (n <= 0) throw std::runtime_error("need at least one environment");
    probe_ = make_();
    layout_json_ = probe_->observation_layout().to_json();
  }
  int size() const override { return n_; }
  int observation_size() const override { return probe_->observation_size(); }
  std::string name() const override { return probe_->name(); }
  std::string observation_layout_json() const override { return layout_json_; }
  float step_seconds() const override {
    if (auto* plane = dynamic_cast<const PlaneEnv*>(probe_.get())) return plane->config().step_seconds;
    return BatchEnv::step_seconds();
  }
  Env* env(int i) override { return vec_ ? &vec_->env(i) : nullptr; }
  void action_affine(float* offset, float* scale) const override {
    std::fill(offset, offset + action_size(), 0.0f);  // the database mean: an untrained policy walks the average trajectory
    action_unit_scale(*index_->database(), scale);
  }

  void reset(uint64_t seed, float* obs) override {
    // Fresh envs, so nothing from earlier iterations (matcher timers, step counters) leaks in.
    std::vector<std::unique_ptr<Env>> envs;
    envs.reserve(n_);
    for (int i = 0; i < n_; ++i) envs.push_back(make_());
    vec_ = std::make_unique<VecEnv>(std::move(envs), *index_, seed);
    vec_->reset(obs);
  }
  void step(const float* actions, float* obs, StepInfo* infos) override {
    if (!vec_) throw std::logic_error("BatchEnv::step before reset");
    vec_->step(actions, obs, infos);
  }

 private:
  EnvMaker make_;
  const SearchIndex* index_;
  int n_;
  std::unique_ptr<Env> probe_;
  std::string layout_json_;
  std::unique_ptr<VecEnv> vec_;
};

// The obstacle task: its envs are made at the curriculum's level, which end_iteration advances;
// VecBatch makes fresh envs at every reset, so a new level applies from the next iteration.
class CurriculumBatch : public BatchEnv {
 public:
  CurriculumBatch(const Database& db, const SearchIndex& index, int n, ObstacleEnvConfig config, bool curriculum)
      : curriculum_(std::make_shared<Curriculum>(curriculum)) {
    std::shared_ptr<const Curriculum> cur = curriculum_;
    const Database* d = &db;
    const SearchIndex* ix = &index;
    inner_ = std::make_unique<VecBatch>(
        [cur, d, ix, config] {
          ObstacleEnvConfig c = config;
          c.level = cur->level;
          return std::unique_ptr<Env>(new ObstacleEnv(*d, *ix, c));
        },
        index, n);
  }
  int size() const override { return inner_->size(); }
  int observation_size() const override { return inner_->observation_size(); }
  std::string name() const override { return inner_->name(); }
  std::string observation_layout_json() const override { return inner_->observation_layout_json(); }
  Env* env(int i) override { return inner_->env(i); }
  void action_affine(float* offset, float* scale) const override { inner_->action_affine(offset, scale); }
  void reset(uint64_t seed, float* obs) override { inner_->reset(seed, obs); }
  void step(const float* actions, float* obs, StepInfo* infos) override { inner_->step(actions, obs, infos); }
  int level() const override { return curriculum_->level; }
  void set_level(int level) override { curriculum_->set_level(level); }
  void end_iteration(double success_ratio) override { curriculum_->end_iteration(success_ratio); }

 private:
  std::shared_ptr<Curriculum> curriculum_;
  std::unique_ptr<VecBatch> inner_;
};

}  // namespace

std::unique_ptr<BatchEnv> make_vec_batch(EnvMaker make, const SearchIndex& index, int n) {
  return std::make_unique<VecBatch>(std::move(make), index, n);
}

std::unique_ptr<BatchEnv> make_task_batch(const std::string& env_name, const Database& db,
                                          const SearchIndex& index, int n) {
  return make_task_batch(env_name, db, index, n, TaskOptions{});
}

ObstacleEnvConfig obstacle_env_config(const TaskOptions& options) {
  ObstacleEnvConfig config;
  config.hit_reward = options.hit_reward;
  config.field = options.field;
  config.sensor.lookahead = options.sensor_lookahead;
  config.terms = options.terms;
  return config;
}

std::unique_ptr<BatchEnv> make_task_batch(const std::string& env_name, const Database& db,
                                          const SearchIndex& index, int n, const TaskOptions& options) {
  if (env_name == "obstacles") {
    return std::make_unique<CurriculumBatch>(db, index, n, obstacle_env_config(options), options.curriculum);
  }
  if (env_name == "plane") {
    const Database* d = &db;
    const SearchIndex* ix = &index;
    PlaneEnvConfig config;
    config.terms = options.terms;
    return make_vec_batch([d, ix, config] { return std::unique_ptr<Env>(new PlaneEnv(*d, *ix, config)); }, index, n);
  }
  throw std::runtime_error("unknown env '" + env_name + "' (known: plane, obstacles)");
}

std::unique_ptr<BatchEnv> make_eval_batch(const std::string& env_name, const Database& db, const SearchIndex& index,
                                          int n, TaskOptions options) {
  options.curriculum = false;
  auto batch = make_task_batch(env_name, db, index, n, options);
  batch->set_level(kCurriculumMaxLevel);  // no-op for plane
  return batch;
}

}  // namespace mmrl::tasks
