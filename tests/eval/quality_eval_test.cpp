// The motion-quality episodes of `mmrl eval`: the same episodes as evaluate(), and the pose as the page
// shows it (feet locked on contacts) measured beside the animation as played.
#include <catch2/catch.hpp>

#include "native/eval/baseline_controller.h"
#include "native/eval/evaluate.h"
#include "native/eval/full_pose_env.h"
#include "native/eval/quality_eval.h"
#include "native/tasks/task_env.h"
#include "shared/db/database_sources.h"

using namespace mmrl;

TEST_CASE("quality episodes agree with evaluate and measure the foot-locked pose beside the played one", "[eval][quality]") {
  const Database db = build_default_database(7, 3.0, true);
  const SearchIndex index(db);
  const int episodes = 6;
  const uint64_t seed = 4242;
  auto batch = tasks::make_task_batch("plane", db, index, episodes);
  const eval::EvalResult plain = eval::evaluate(*batch, eval::baseline_controller(), seed, batch->step_seconds());

  eval::QualityEvalOptions o;
  o.episodes = episodes;
  o.seed = seed;
  const eval::QualityEvalResult q =
      eval::evaluate_quality(eval::full_pose_env_maker("plane", db, index), eval::baseline_controller(), o);
  CHECK(q.arrival.successes == static_cast<int>(plain.success_ratio * episodes + 0.5));
  // Every played frame is measured twice: as played and as shown.
  REQUIRE(q.motion.frames > 0);
  CHECK(q.shown.frames == q.motion.frames);
  CHECK(q.shown.transitions == q.motion.transitions);
  // The lock holds planted feet: far less skate than the animation as played (the page: 0.28 -> 0.11 cm/frame).
  REQUIRE(q.motion.foot_skate.samples > 0);
  CHECK(q.shown.foot_skate.mean < 0.5 * q.motion.foot_skate.mean);
  // The root is the animation's either way: the lock moves legs, not the character.
  CHECK(q.shown.root_speed.p99 == Approx(q.motion.root_speed.p99));

  o.foot_lock = false;
  const eval::QualityEvalResult without =
      eval::evaluate_quality(eval::full_pose_env_maker("plane", db, index), eval::baseline_controller(), o);
  CHECK(without.shown.frames == 0);
  CHECK(without.motion.foot_skate.mean == Approx(q.motion.foot_skate.mean));
}

TEST_CASE("obstacle quality episodes are the eval batch's episodes at level 10", "[eval][quality][obstacles]") {
  const Database db = build_default_database(7, 3.0, true);
  const SearchIndex index(db);
  const int episodes = 8;
  const uint64_t seed = 777;
  tasks::TaskOptions options;
  options.field.count = 40;  // a scene other than the default: the quality episodes must follow it
  auto batch = tasks::make_eval_batch("obstacles", db, index, episodes, options);
  const eval::EvalResult plain = eval::evaluate(*batch, eval::baseline_controller(), seed, batch->step_seconds());

  const ObstacleEnvConfig scene = tasks::obstacle_env_config(options);
  eval::QualityEvalOptions o;
  o.episodes = episodes;
  o.seed = seed;
  o.click = ClickTargetRule{};
  const eval::QualityEvalResult q = eval::evaluate_quality(
      eval::full_pose_env_maker("obstacles", db, index, PlaneEnvConfig{}, scene), eval::baseline_controller(), o);
  CHECK(q.arrival.successes == static_cast<int>(plain.success_ratio * episodes + 0.5));
  CHECK(q.arrival.successes < episodes);  // some baseline walks end on a disc: those episodes end there too
  REQUIRE(q.motion.frames > 0);
  CHECK(q.motion.foot_skate.samples > 0);
  CHECK(q.shown.frames == q.motion.frames);
}
