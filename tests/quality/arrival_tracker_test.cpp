// The arrival tracker on hand-built root paths with known answers: time to target, overshoot, the
// settle rule (settle_speed held for settle_hold, within settle_window of success), final state.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "shared/quality/arrival_tracker.h"

using namespace mmrl;

namespace {
constexpr float kFps = 60.0f;
constexpr double kFrame = 1.0 / 60.0;

// Walks the root along `path(t)` (metres, t in seconds) frame by frame for `seconds`, marking
// success at the first frame within 0.5 m of the goal (3 m ahead), as a player's rule would.
ArrivalRun walk(const std::function<Vec3(double)>& path, double seconds) {
  ArrivalTracker tr(kFps);
  const Vec3 goal(0.0f, 0.0f, 3.0f);
  tr.begin(goal, path(0.0));
  for (int k = 1; k <= static_cast<int>(std::lround(seconds * kFps)); ++k) {
    const Vec3 p = path(k * kFrame);
    tr.add_frame(p);
    if ((p - goal).norm() < 0.5f) tr.mark_success();
  }
  return tr.run();
}

// 1 m/s forward from the origin, stopping at z = stop; after `pause_at` it may stand for `pause`
// seconds and walk on (to come back to it later the test gives another path).
Vec3 forward_until(double t, double stop) { return Vec3(0.0f, 0.0f, static_cast<float>(std::min(t, stop))); }
}  // namespace

TEST_CASE("arriving at 1 m/s and stopping 0.3 m past the target: time, overshoot, settle time", "[quality][arrival]") {
  const ArrivalRun r = walk([](double t) { return forward_until(t, 3.3); }, 5.0);
  REQUIRE(r.success);
  CHECK(r.time_to_target == Approx(2.5 + kFrame).margin(1e-6));  // the first frame past 2.5 m
  CHECK(r.near);
  CHECK(r.overshoot == Approx(0.3).margin(1e-4));
  // At rest from the first still frame (3.3 s + one frame), held 0.5 s: settled 0.8 s after success.
  CHECK(r.settled);
  CHECK(r.settle_seconds == Approx(0.8).margin(1e-4));
  CHECK(r.final_distance == Approx(0.3).margin(1e-4));
  CHECK(r.final_speed == Approx(0.0).margin(1e-6));
  CHECK(r.speed_after_settle == Approx(0.0).margin(1e-6));
  CHECK(r.seconds == Approx(5.0).margin(1e-6));
}

TEST_CASE("circling the target at 1 m/s never settles", "[quality][arrival]") {
  const auto path = [](double t) {
    if (t <= 2.6) return forward_until(t, 2.6);
    const double a = (t - 2.6) / 0.4;  // 1 m/s on a 0.4 m circle round the target
    return Vec3(static_cast<float>(0.4 * std::sin(a)), 0.0f, static_cast<float>(3.0 - 0.4 * std::cos(a)));
  };
  const ArrivalRun r = walk(path, 6.0);
  REQUIRE(r.success);
  CHECK_FALSE(r.settled);
  CHECK(r.settle_seconds == -1);
  CHECK(r.final_speed == Approx(1.0).epsilon(1e-2));
}

TEST_CASE("a pause shorter than settle_hold is no rest, resting later than the window is timed, not settled",
          "[quality][arrival]") {
  // Stops at 3.0 m (success at 2.5 s + a frame), stands 0.3 s, walks 0.2 m on, stops for good.
  const auto stop_and_go = [](double rest_at) {
    return [rest_at](double t) {
      if (t <= 3.0) return forward_until(t, 3.0);
      if (t <= 3.3) return Vec3(0.0f, 0.0f, 3.0f);
      return Vec3(0.0f, 0.0f, static_cast<float>(3.0 + std::min(t - 3.3, rest_at - 3.3)));
    };
  };
  const ArrivalRun soon = walk(stop_and_go(3.5), 6.0);
  REQUIRE(soon.success);
  CHECK(soon.settled);
  CHECK(soon.settle_seconds == Approx(3.5 - 2.5).margin(1e-4));  // not the 0.3 s pause at 0.5 s
  const ArrivalRun late = walk(stop_and_go(5.0), 7.0);
  CHECK_FALSE(late.settled);
  CHECK(late.settle_seconds == Approx(5.0 - 2.5).margin(1e-4));
}

TEST_CASE("summary: success and settled ratios over the runs", "[quality][arrival]") {
  ArrivalRun settled, unsettled, failed;
  settled.success = settled.settled = settled.near = true, settled.time_to_target = 2, settled.settle_seconds = 0.5;
  unsettled.success = unsettled.near = true, unsettled.time_to_target = 4;
  const ArrivalSummary s = summarize_arrivals({settled, unsettled, failed});
  CHECK(s.runs == 3);
  CHECK(s.successes == 2);
  CHECK(s.success_ratio == Approx(2.0 / 3.0));
  CHECK(s.settled_ratio == Approx(0.5));
  CHECK(s.time_to_target.mean == Approx(3.0));
  CHECK(s.settle_seconds.mean == Approx(0.5));
}
