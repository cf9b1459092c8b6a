// `mmrl click`: the page's plane mode replayed natively, for one user click: the character starts
// as the page starts it (reset with --seed, target 0.5 m right and 4 m ahead of the start), walks
// for --walk seconds, then a target is set --distance metres away at --angle degrees from its
// facing (positive: to its left). The controller acts every 0.2 s as the page does (the matcher's
// own search_and_transition) and, with the arrival rule, stops at the target. Prints the played
// frames every 0.1 s and the quality report of the click.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "native/cli/commands.h"
#include "native/onnx/onnx_policy.h"
#include "native/tasks/run_database.h"
#include "shared/env/arrival.h"
#include "shared/env/baseline.h"
#include "shared/env/plane_env.h"
#include "shared/quality/arrival_tracker.h"
#include "shared/quality/motion_quality.h"
#include "shared/quality/quality_format.h"

namespace {

using namespace mmrl;

struct ClickArgs {
  std::string policy, controller, db, cache = "runs/.cache", json;
  uint64_t seed = 1;
  float walk = 2.5f, distance = 6.0f, angle = 90.0f, seconds = 8.0f;
  bool arrival = true, trace = true;
};

void run_click(const ClickArgs& a) {
  if (a.policy.empty() == a.controller.empty()) throw std::runtime_error("click: give exactly one of --policy or --controller baseline");
  if (!a.controller.empty() && a.controller != "baseline") throw std::runtime_error("click: the only controller is 'baseline'");
  const Database db = tasks::run_database(a.db, a.cache);
  const SearchIndex index(db);
  PlaneEnvConfig config;
  config.matcher.full_pose = true;
  PlaneEnv env(db, index, config);
  std::unique_ptr<onnx_policy::OnnxPolicy> policy;
  if (!a.policy.empty()) {
    policy = std::make_unique<onnx_policy::OnnxPolicy>(onnx_policy::OnnxPolicy::load(a.policy));
    policy->check_compatible("plane", env.observation_layout().to_json(), db.id);
  }
  std::mt19937_64 rng(a.seed);
  env.reset(rng);
  Matcher& m = env.matcher();
  env.set_goal(m.root_position() + Vec3(0.5f, 0.0f, 4.0f));

  QualityMeter meter(db);
  ArrivalTracker tracker(db.fps);
  bool clicked = false, arrived = false;
  double t = 0;
  int frames = 0;
  const int J = db.roles.hips;
  m.set_frame_listener([&](const Matcher& played) {
    ++frames;
    t = frames / db.fps;
    if (!clicked) return;
    meter.add(played);
    tracker.add_frame(played.root_position());
    if (a.trace && frames % 6 == 0) {
      const auto& p = played.world_positions();
      const Vec3 g = env.goal() - played.root_position();
      std::printf("%6.2f  frame %6d %-22s  root %6.2f %6.2f  yaw %7.1f  speed %5.2f  hips %.2f  ankles %.2f %.2f  to target %5.2f%s\n",
                  t, played.frame(), db.clip_names[db.clip_of(played.frame())].c_str(), p[0].x(), p[0].z(),
                  played.root_yaw() * 57.2958f, db.root_velocities[played.frame()].norm(), p[J].y(),
                  p[db.roles.left_foot].y(), p[db.roles.right_foot].y(), std::hypot(g.x(), g.z()),
                  arrived ? "  (arrived)" : "");
    }
  });
  std::vector<float> obs(env.observation_size());
  float action[ActionLayout::kSize], clean[ActionLayout::kSize];
  const float step = config.step_seconds;
  const double end = a.walk + a.seconds;
  while (t < end - 1e-6) {
    if (!clicked && t >= a.walk - 1e-6) {
      clicked = true;
      const float yaw = m.root_yaw() + a.angle * 3.14159265f / 180.0f;
      env.set_goal(m.root_position() + a.distance * Vec3(std::sin(yaw), 0.0f, std::cos(yaw)));
      meter.add(m);
      tracker.begin(env.goal(), m.root_position());
      arrived = false;
      std::printf("click at %.2f s: target %.2f %.2f (%.1f m, %.0f deg)\n", t, env.goal().x(), env.goal().z(),
                  a.distance, a.angle);
    }
    // The page's RL step: success is tested at the step, then the arrival rule takes over.
    if (clicked && !arrived && env.goal_local().norm() < config.success_radius) {
      arrived = a.arrival;
      tracker.mark_success();
    }
    if (arrived) {
      arrival_action(m, env.goal(), ArrivalRule{}, action);
    } else if (policy) {
      env.observe(obs.data());
      policy->run(obs.data(), 1, action);
    } else {
      baseline_action(m, env.goal(), BaselineConfig{}, action);
    }
    if (sanitize_action(db, action, clean)) m.search_and_transition(clean);
    m.advance(step);
  }
  const MotionQuality q = meter.report();
  std::vector<ArrivalRun> runs{tracker.run()};
  const ArrivalSummary s = summarize_arrivals(runs);
  std::printf("%s", format_quality_table({{policy ? "policy" : "baseline", &q, &s}}).c_str());
  const ArrivalRun& r = tracker.run();
  std::printf("  click: success %s at %.2f s, settled %s (%.2f s after), final distance %.2f m\n",
              r.success ? "yes" : "no", r.time_to_target, r.settled ? "yes" : "no", r.settle_seconds, r.final_distance);
  if (!a.json.empty())
    std::ofstream(a.json) << "{\"quality\":" << motion_quality_json(q) << ",\"arrival\":" << arrival_run_json(r) << "}\n";
}

mmrl::cli::Registrar reg("click", [](CLI::App& app) {
  auto a = std::make_shared<ClickArgs>();
  CLI::App* cmd = app.add_subcommand("click", "Replay the page's plane mode for one click and measure it");
  cmd->add_option("--policy", a->policy, "ONNX plane policy")->check(CLI::ExistingFile);
  cmd->add_option("--controller", a->controller, "baseline");
  cmd->add_option("--db", a->db, "database file")->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cmd->add_option("--seed", a->seed, "the page's seed (Character reset)")->capture_default_str();
  cmd->add_option("--walk", a->walk, "seconds of the page's first walk before the click")->capture_default_str();
  cmd->add_option("--distance", a->distance, "metres from the character to the click")->capture_default_str();
  cmd->add_option("--angle", a->angle, "degrees from its facing, positive to its left")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "seconds played after the click")->capture_default_str();
  cmd->add_flag("!--no-arrival", a->arrival, "keep the controller acting inside the success radius");
  cmd->add_flag("!--no-trace", a->trace, "do not print the frames");
  cmd->add_option("--json", a->json, "write the click's quality figures as JSON here");
  cmd->callback([a] { run_click(*a); });
});

}  // namespace
