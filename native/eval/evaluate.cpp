#include "native/eval/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mmrl::eval {

EvalResult evaluate(BatchEnv& batch, const Controller& controller, uint64_t seed, float step_seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = batch.size(), d = batch.observation_size(), A = BatchEnv::action_size();
  std::vector<float> obs(static_cast<size_t>(n) * d), actions(static_cast<size_t>(n) * A);
  std::vector<StepInfo> infos(n);
  std::vector<double> returns(n, 0.0);
  EvalResult r;
  r.episodes = n;
  r.lengths.assign(n, 0);
  r.success.assign(n, 0);
  std::vector<uint8_t> finished(n, 0);
  int remaining = n;

  batch.reset(seed, obs.data());
  // Finished envs keep stepping (they restart on their own) but nothing of theirs is counted.
  for (int step = 0; remaining > 0; ++step) {
    if (step > 1000000) throw std::runtime_error("evaluate: episodes never end");
    controller(batch, obs.data(), n, actions.data());
    batch.step(actions.data(), obs.data(), infos.data());
    for (int i = 0; i < n; ++i) {
      if (finished[i]) continue;
      returns[i] += infos[i].reward;
      r.lengths[i] += 1;
      if (infos[i].done) {
        finished[i] = 1;
        --remaining;
        r.success[i] = infos[i].success ? 1 : 0;
        r.collisions += infos[i].collision ? 1 : 0;
      }
    }
  }

  std::vector<double> times;
  for (int i = 0; i < n; ++i) {
    r.mean_return += returns[i] / n;
    if (r.success[i]) times.push_back(r.lengths[i] * static_cast<double>(step_seconds));
  }
  r.successes = static_cast<int>(times.size());
  r.success_ratio = static_cast<double>(r.successes) / n;
  if (!times.empty()) {
    for (double t : times) r.time_mean += t / times.size();
    for (double t : times) r.time_std += (t - r.time_mean) * (t - r.time_mean) / times.size();
    r.time_std = std::sqrt(r.time_std);
    std::sort(times.begin(), times.end());
    const size_t h = times.size() / 2;
    r.time_median = times.size() % 2 ? times[h] : 0.5 * (times[h - 1] + times[h]);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace mmrl::eval
