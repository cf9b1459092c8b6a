#include "native/eval/quality_eval.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "shared/pose/display_pose.h"

namespace mmrl::eval {
namespace {

// The envs, for controllers that read them (the baseline); stepped by evaluate_quality itself.
class Lockstep : public tasks::BatchEnv {
 public:
  explicit Lockstep(std::vector<std::unique_ptr<Env>>& envs) : envs_(envs) {}
  int size() const override { return static_cast<int>(envs_.size()); }
  int observation_size() const override { return envs_[0]->observation_size(); }
  std::string name() const override { return envs_[0]->name(); }
  std::string observation_layout_json() const override { return envs_[0]->observation_layout().to_json(); }
  float step_seconds() const override { return envs_[0]->step_seconds(); }
  Env* env(int i) override { return envs_[i].get(); }
  void reset(uint64_t, float*) override { throw std::logic_error("Lockstep: reset by evaluate_quality"); }
  void step(const float*, float*, StepInfo*) override { throw std::logic_error("Lockstep: stepped by evaluate_quality"); }

 private:
  std::vector<std::unique_ptr<Env>>& envs_;
};

enum class Phase { kRunning, kArrived, kFinished };

}  // namespace

QualityEvalResult evaluate_quality(const tasks::EnvMaker& make, const eval::Controller& controller,
                                   const QualityEvalOptions& o) {
  if (o.episodes <= 0) throw std::invalid_argument("evaluate_quality: episodes must be > 0");
  if (!(o.after_success >= 0.0f)) throw std::invalid_argument("evaluate_quality: after_success must be >= 0");
  const auto t0 = std::chrono::steady_clock::now();
  const int n = o.episodes;
  std::vector<std::unique_ptr<Env>> envs;
  std::vector<QualityMeter> meters, shown;
  std::vector<DisplayPose> displays;
  std::vector<ArrivalTracker> trackers;
  for (int i = 0; i < n; ++i) {
    envs.push_back(make());
    const Matcher& m = envs[i]->matcher();
    if (!m.config().full_pose) throw std::invalid_argument("evaluate_quality: the envs must play their full pose");
    meters.emplace_back(m.database(), o.thresholds);
    if (o.foot_lock) {
      shown.emplace_back(m.database(), o.thresholds);
      displays.emplace_back(m.database(), o.foot_lock_config);
    }
    trackers.emplace_back(m.database().fps, o.arrival_config);
  }
  const int d = envs[0]->observation_size(), A = Env::action_size();
  std::vector<Vec3> goals(n);
  std::vector<ClickTarget> clicks(n, ClickTarget(o.click));
  std::vector<GoalTask*> tasks(n);
  for (int i = 0; i < n; ++i) {
    std::mt19937_64 rng(o.seed + static_cast<uint64_t>(i));
    envs[i]->reset(rng);
    if (!envs[i]->target(goals[i])) throw std::invalid_argument("evaluate_quality: env '" + envs[i]->name() + "' has no target");
    tasks[i] = dynamic_cast<GoalTask*>(envs[i].get());
    if (!tasks[i]) throw std::invalid_argument("evaluate_quality: env '" + envs[i]->name() + "' is no goal task");
    clicks[i].update(*tasks[i]);
    Matcher& m = envs[i]->matcher();
    trackers[i].begin(goals[i], m.root_position());
    QualityMeter* meter = &meters[i];
    ArrivalTracker* tracker = &trackers[i];
    QualityMeter* shown_meter = o.foot_lock ? &shown[i] : nullptr;
    DisplayPose* display = o.foot_lock ? &displays[i] : nullptr;
    const float dt = 1.0f / m.database().fps;
    auto measure = [meter, shown_meter, display, dt](const Matcher& played) {
      meter->add(played);
      if (!display) return;
      display->update(played, dt);
      shown_meter->add(PlayedFrame{played.frame(), display->positions().data(), played.root_rotation()});
    };
    measure(m);
    m.set_frame_listener([measure, tracker](const Matcher& played) {
      measure(played);
      tracker->add_frame(played.root_position());
    });
  }
  Lockstep batch(envs);
  std::vector<float> obs(static_cast<size_t>(n) * d), actions(static_cast<size_t>(n) * A);
  std::vector<Phase> phase(n, Phase::kRunning);
  std::vector<int> left(n, 0);
  const int after_steps = static_cast<int>(std::ceil(o.after_success / envs[0]->step_seconds() - 1e-4));
  for (int active = n, step = 0; active > 0; ++step) {
    if (step > 1000000) throw std::runtime_error("evaluate_quality: episodes never end");
    for (int i = 0; i < n; ++i)
      if (phase[i] != Phase::kFinished) envs[i]->observe(&obs[static_cast<size_t>(i) * d]);
    controller(batch, obs.data(), n, actions.data());
    for (int i = 0; i < n; ++i) {
      if (phase[i] == Phase::kFinished) continue;
      float* a = &actions[static_cast<size_t>(i) * A];
      if (clicks[i].stopping()) clicks[i].arrival_query(*tasks[i], a);
      const StepInfo info = envs[i]->step(a);
      clicks[i].update(*tasks[i]);
      if (phase[i] == Phase::kRunning && info.success) {
        trackers[i].mark_success();
        phase[i] = Phase::kArrived;
        left[i] = after_steps;
      } else if (phase[i] == Phase::kRunning && info.done) {
        phase[i] = Phase::kFinished;
      }
      if (phase[i] == Phase::kArrived && left[i]-- <= 0) phase[i] = Phase::kFinished;
      if (phase[i] == Phase::kFinished) {
        envs[i]->matcher().set_frame_listener(nullptr);
        --active;
      }
    }
  }
  QualityEvalResult r;
  for (int i = 1; i < n; ++i) meters[0].merge(meters[i]);
  r.motion = meters[0].report();
  if (o.foot_lock) {
    for (int i = 1; i < n; ++i) shown[0].merge(shown[i]);
    r.shown = shown[0].report();
  }
  for (const ArrivalTracker& t : trackers) r.runs.push_back(t.run());
  r.arrival = summarize_arrivals(r.runs);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace mmrl::eval
