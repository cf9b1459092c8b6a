// `mmrl click`: the page's plane mode replayed natively, for one user click: the character starts
// as the page starts it (reset with --seed, target 0.5 m right and 4 m ahead of the start), walks
// for --walk seconds, then a target is set --distance metres away at --angle degrees from its
// facing (positive: to its left), on that frame. The env's step is played frame by frame as the
// page's Character plays it (begin_step, the search, start_step, play_frame); the controller acts
// every 0.2 s under the page's click rules (shared/env/click_target.h): a far target is
// presented as training presents goals, and on arrival the character comes to rest at the target.
// Prints the played frames every 0.1 s and the quality report of the click.
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "native/cli/click_rule_options.h"
#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/onnx/onnx_policy.h"
#include "native/tasks/run_database.h"
#include "shared/env/click_target.h"
#include "shared/db/features.h"
#include "shared/env/baseline.h"
#include "shared/env/plane_env.h"
#include "shared/io/atomic_file.h"
#include "shared/quality/arrival_tracker.h"
#include "shared/quality/motion_quality.h"
#include "shared/quality/quality_format.h"

namespace {

using namespace mmrl;

struct ClickArgs {
  std::string policy, controller, db, cache = "runs/.cache", json;
  uint64_t seed = 1;
  float walk = 2.5f, distance = 6.0f, angle = 90.0f, seconds = 8.0f;
  cli::ClickRuleOptions rule;
  bool arrival = true, trace = true;
};

void run_click(const ClickArgs& a) {
  if (a.policy.empty() == a.controller.empty()) throw std::runtime_error("click: give exactly one of --policy or --controller baseline");
  if (!a.controller.empty() && a.controller != "baseline") throw std::runtime_error("click: the only controller is 'baseline'");
  if (!a.json.empty()) io::check_writable(a.json);  // before the click is played, not after it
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

  const ClickTargetRule rule = cli::with_options(plane_click_rule(config, policy != nullptr), a.rule);
  ClickTarget target(rule);
  target.update(env);
  QualityMeter meter(db);
  ArrivalTracker tracker(db.fps);
  const int J = db.roles.hips;
  const int click_frame = static_cast<int>(std::lround(a.walk * db.fps));
  const int end_frame = click_frame + static_cast<int>(std::lround(a.seconds * db.fps));
  std::vector<float> obs(env.observation_size());
  float action[ActionLayout::kSize], query[feature::kDims];
  StepInfo info;
  bool stepping = false;
  // Frame by frame as the page's World plays it: the click lands on its frame (mid-step, as a
  // person's does), the controller acts when a step has ended.
  for (int frame = 0; frame < end_frame; ++frame) {
    if (frame == click_frame) {
      const float yaw = m.root_yaw() + a.angle * 3.14159265f / 180.0f;
      env.set_goal(m.root_position() + a.distance * Vec3(std::sin(yaw), 0.0f, std::cos(yaw)));
      target.retarget();
      meter.add(m);
      tracker.begin(env.goal(), m.root_position());
      target.update(env);
      if (target.reached()) tracker.mark_success();
      std::printf("click at %.2f s: target %.2f %.2f (%.1f m, %.0f deg), presented at most %.2f m away\n",
                  frame / db.fps, env.goal().x(), env.goal().z(), a.distance, a.angle, rule.present_distance);
    }
    if (!stepping) {
      if (target.stopping() && a.arrival) {
        target.arrival_query(env, action);
      } else if (policy) {
        target.observe(env, obs.data());
        policy->run(obs.data(), 1, action);
      } else {
        baseline_action(m, env.goal(), BaselineConfig{}, action);
      }
      info = StepInfo{};
      SearchResult found;
      if (env.begin_step(action, query, info)) found = index.search(query);
      env.start_step(found, info);
      stepping = true;
    }
    const bool over = env.play_frame(info);
    if (frame >= click_frame) {
      meter.add(m);
      tracker.add_frame(m.root_position());
    }
    // The env's success test, at the step's end: from then on the arrival rule plays.
    if (over) {
      stepping = false;
      const bool was = target.reached();
      target.update(env);
      if (!was && target.reached() && frame >= click_frame) tracker.mark_success();
    }
    if (frame < click_frame) continue;
    const double t = (frame + 1) / db.fps;
    if (a.trace && (frame + 1) % 6 == 0) {
      const auto& p = m.world_positions();
      const Vec3 g = env.goal() - m.root_position();
      std::printf("%6.2f  frame %6d %-22s  root %6.2f %6.2f  yaw %7.1f  speed %5.2f  hips %.2f  ankles %.2f %.2f  to target %5.2f%s\n",
                  t, m.frame(), db.clip_names[db.clip_of(m.frame())].c_str(), p[0].x(), p[0].z(),
                  m.root_yaw() * 57.2958f, db.root_velocities[m.frame()].norm(), p[J].y(),
                  p[db.roles.left_foot].y(), p[db.roles.right_foot].y(), std::hypot(g.x(), g.z()),
                  target.reached() ? "  (reached)" : target.stopping() ? "  (braking)" : "");
    }
  }
  const MotionQuality q = meter.report();
  std::vector<ArrivalRun> runs{tracker.run()};
  const ArrivalSummary s = summarize_arrivals(runs);
  std::printf("%s", format_quality_table({{policy ? "policy" : "baseline", &q, &s}}).c_str());
  const ArrivalRun& r = tracker.run();
  std::printf("  click: success %s at %.2f s, settled %s (%.2f s after), final distance %.2f m, final speed %.2f m/s\n",
              r.success ? "yes" : "no", r.time_to_target, r.settled ? "yes" : "no", r.settle_seconds, r.final_distance,
              r.final_speed);
  if (!a.json.empty())
    io::write_file_atomic(a.json, "{\"quality\":" + motion_quality_json(q) + ",\"arrival\":" + arrival_run_json(r) + "}\n");
}

mmrl::cli::Registrar reg("click", [](CLI::App& app) {
  auto a = std::make_shared<ClickArgs>();
  CLI::App* cmd = app.add_subcommand("click", "Replay the page's plane mode for one click and measure it");
  cmd->add_option("--policy", a->policy, "ONNX plane policy")->check(CLI::ExistingFile);
  cmd->add_option("--controller", a->controller, "baseline");
  cmd->add_option("--db", a->db, "database file")->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cmd->add_option("--seed", a->seed, "the page's seed (Character reset)")->capture_default_str()->check(mmrl::cli::any_seed());
  cmd->add_option("--walk", a->walk, "seconds of the page's first walk before the click")->capture_default_str()
      ->check(mmrl::cli::in_range<float>(0.0f, 600.0f));
  cmd->add_option("--distance", a->distance, "metres from the character to the click")->capture_default_str()
      ->check(mmrl::cli::in_range<float>(0.0f, 1000.0f));
  cmd->add_option("--angle", a->angle, "degrees from its facing, positive to its left")->capture_default_str()
      ->check(mmrl::cli::in_range<float>(-360.0f, 360.0f));
  cmd->add_option("--seconds", a->seconds, "seconds played after the click")->capture_default_str()
      ->check(mmrl::cli::in_range<float>(0.0f, 3600.0f));
  cmd->add_flag("!--no-arrival", a->arrival, "keep the controller acting inside the success radius");
  mmrl::cli::add_click_rule_options(cmd, &a->rule);
  cmd->add_flag("!--no-trace", a->trace, "do not print the frames");
  cmd->add_option("--json", a->json, "write the click's quality figures as JSON here");
  cmd->callback([a] { run_click(*a); });
});

}  // namespace
