// `mmrl eval`: fixed evaluation episodes for an ONNX policy (run by the native ONNX evaluator), a
// run's checkpoint (the trainer's own network), the spring baseline or the planner; prints success ratio, time to target (mean, std, median), return.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "native/cli/click_rule_options.h"
#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/eval/onnx_controller.h"
#include "native/eval/baseline_controller.h"
#include "native/eval/eval_report.h"
#include "native/eval/noisy_controller.h"
#include "native/eval/planner_controller.h"
#include "native/eval/presented_controller.h"
#include "native/eval/search_controller.h"
#include "native/tasks/run_database.h"
#include "native/tasks/task_env.h"
#include "native/eval/quality_eval.h"
#include "native/ppo/run_info.h"
#include "native/ppo/trainer.h"
#include "native/eval/full_pose_env.h"
#include "shared/env/click_target.h"
#include "shared/env/obstacle_env.h"
#include "shared/io/atomic_file.h"
#include "shared/quality/captured_reference.h"
#include "shared/quality/quality_format.h"

namespace {

using namespace mmrl;
namespace fs = std::filesystem;

struct EvalArgs {
  std::string policy, checkpoint, controller, env, db, cache = "runs/.cache", json;
  int episodes = 100;
  float action_noise = 0.0f;
  int proposals = 0;  // > 0: search among that many proposals (ProposalSearchConfig)
  ProposalSearchConfig search;
  uint64_t noise_seed = 1;
  PlannerConfig planner;
  uint64_t seed = 1000003;  // the trainer's default eval_seed
  bool quality = true;      // the motion-quality report (native/eval/quality_eval.h)
  cli::ClickRuleOptions click;  // plane: the page's click rules, as the policy's goal is presented and in quality episodes
  ObstacleFieldConfig scene;    // obstacles: the discs (a policy plays in the scene it was trained in)
};

// Said on stdout when a policy plays in another scene than it trained in.
void print_scene_notice(const char* what, const ObstacleFieldConfig& trained, const ObstacleFieldConfig& played) {
  if (trained.count == played.count && trained.arena == played.arena && trained.max_speed == played.max_speed) return;
  std::printf("%s trained with %d discs in a %.1f m arena, played with %d in %.1f m", what, trained.count, trained.arena,
              played.count, played.arena);
  if (trained.max_speed != played.max_speed)
    std::printf(" (discs up to %.2f m/s, trained up to %.2f)", played.max_speed, trained.max_speed);
  std::printf("\n");
}

// The sensor's predicted planes an obstacle policy observes (its layout's sensor_lookahead_j params): the
// sensor is what the policy reads, so it is played with its own, whatever the scene.
std::vector<float> policy_sensor_lookahead(const onnx_policy::OnnxPolicy& policy) {
  const nlohmann::json layout = nlohmann::json::parse(policy.metadata().observation_layout_json, nullptr, false);
  std::vector<float> times;
  if (layout.is_discarded() || !layout.contains("params") || !layout["params"].is_object()) return SensorConfig{}.lookahead;
  const auto& p = layout["params"];
  for (int j = 0; p.contains("sensor_lookahead_" + std::to_string(j)); ++j) {
    const auto& t = p["sensor_lookahead_" + std::to_string(j)];
    if (!t.is_number()) break;
    times.push_back(t.get<float>());
  }
  return times;
}

// The observation layout the policy must have. Its scene parameters (disc count, arena) name the scene it was
// trained in; they do not change what it observes, so an obstacle policy may be played in another scene (said
// on stdout): the comparison then takes them from the policy, everything else from the env.
std::string layout_to_check(const onnx_policy::OnnxPolicy& policy, const std::string& env, const tasks::TaskOptions& options,
                            const std::string& env_layout) {
  if (env != "obstacles" || policy.metadata().env != env) return env_layout;
  const nlohmann::json trained = nlohmann::json::parse(policy.metadata().observation_layout_json, nullptr, false);
  if (trained.is_discarded() || !trained.contains("params")) return env_layout;
  const auto& p = trained["params"];
  const ObstacleFieldConfig& scene = options.field;
  ObstacleEnvConfig c;
  c.field = scene;
  if (p.contains("obstacle_count") && p["obstacle_count"].is_number()) c.field.count = p["obstacle_count"].get<int>();
  if (p.contains("arena") && p["arena"].is_number()) c.field.arena = p["arena"].get<float>();
  if (c.field.count == scene.count && c.field.arena == scene.arena) return env_layout;
  print_scene_notice("policy", c.field, scene);
  return obstacle_observation_layout(c).to_json();
}

void run_eval(const EvalArgs& a) {
  if (a.policy.empty() + a.checkpoint.empty() + a.controller.empty() != 2)
    throw std::runtime_error("eval: give exactly one of --policy, --checkpoint or --controller");
  if (!a.json.empty()) io::check_writable(a.json);  // before the evaluation, not after it
  std::unique_ptr<onnx_policy::OnnxPolicy> policy;
  std::string env = a.env;
  ppo::PpoConfig trained;
  if (!a.policy.empty()) {
    policy = std::make_unique<onnx_policy::OnnxPolicy>(onnx_policy::OnnxPolicy::load(a.policy));
    if (env.empty()) env = policy->metadata().env;
  } else if (!a.checkpoint.empty()) {
    trained = ppo::Trainer::checkpoint_config(a.checkpoint);
    if (!env.empty() && env != trained.env)
      throw std::runtime_error("eval: " + a.checkpoint + " was trained on " + trained.env + ", not " + env);
    env = trained.env;
  } else if (a.controller != "baseline" && a.controller != "planner") {
    throw std::runtime_error("eval: unknown controller '" + a.controller + "' (known: baseline, planner)");
  }
  if (env.empty()) env = a.controller == "planner" ? "obstacles" : "plane";
  const Database db = tasks::run_database(a.db, a.cache);
  const SearchIndex index(db);
  // obstacles: at the hardest level, as the trainer's final evaluation
  tasks::TaskOptions options;
  options.field = a.scene;
  if (env == "obstacles" && !a.checkpoint.empty()) options.sensor_lookahead = trained.sensor_lookahead;
  if (env == "obstacles" && policy && policy->metadata().env == env) options.sensor_lookahead = policy_sensor_lookahead(*policy);
  auto batch = tasks::make_eval_batch(env, db, index, a.episodes, options);
  const ClickTargetRule click = cli::with_options(plane_click_rule(PlaneEnvConfig{}, a.controller.empty()), a.click);
  eval::Controller base;  // the controller itself; `played` adds action noise and the search
  std::string label;
  std::unique_ptr<ppo::Trainer> trainer;  // --checkpoint: the trainer's own network plays
  if (!a.checkpoint.empty()) {
    const fs::path run_json = fs::path(a.checkpoint).parent_path() / "run.json";
    if (fs::exists(run_json) && ppo::read_run_info(run_json.parent_path().string()).database_id != db.id)
      throw std::runtime_error("eval: " + a.checkpoint + " was trained on another database");
    trainer = std::make_unique<ppo::Trainer>(trained, tasks::make_task_batch(env, db, index, trained.num_envs, ppo::task_options(trained)));
    trainer->load_checkpoint(a.checkpoint);
    if (env == "obstacles") print_scene_notice("checkpoint", ppo::task_options(trained).field, options.field);
    base = [t = trainer.get()](tasks::BatchEnv&, const float* obs, int n, float* act) { t->act_mean(obs, n, act); };
    label = a.checkpoint;
    if (env == "plane") base = eval::with_goal_presentation(std::move(base), click.present_distance);
  } else if (policy) {
    policy->check_compatible(env, layout_to_check(*policy, env, options, batch->observation_layout_json()), db.id);
    base = eval::onnx_controller(*policy);
    label = a.policy;
    if (env == "plane")  // the page's presentation of far goals (a no-op on goals the task trains on)
      base = eval::with_goal_presentation(std::move(base), click.present_distance);
  } else {
    base = a.controller == "planner" ? eval::planner_controller(a.planner) : eval::baseline_controller();
    label = a.controller;
  }
  if (a.action_noise > 0) label += " + action noise " + std::to_string(a.action_noise);
  if (a.proposals > 0 && env != "obstacles") throw std::runtime_error("eval: --proposals needs the obstacle task");
  if (a.proposals > 0) label += " + search of " + std::to_string(a.proposals) + " proposals";
  // Noise and the search draw random numbers: each pass gets its own draws from the same seed. With noise the
  // quality pass plays the evaluation's episodes; the search draws only where a proposal fails its look-ahead,
  // and on episodes that have ended too, so with it the quality episodes may part from the evaluation's.
  auto played = [&](std::shared_ptr<eval::SearchLog> log) {
    eval::Controller c = eval::with_action_noise(base, a.action_noise, a.noise_seed);
    if (a.proposals <= 0) return c;
    ProposalSearchConfig search = a.search;
    search.proposals = a.proposals;
    search.look.horizon = a.planner.horizon;
    return eval::with_proposal_search(std::move(c), search, a.noise_seed, std::move(log));
  };
  auto search_log = std::make_shared<eval::SearchLog>();
  const eval::Controller controller = played(search_log);
  std::string where = env;  // the scene too, when it is not the task's own
  if (env == "obstacles" && (a.scene.count != ObstacleFieldConfig{}.count || a.scene.arena != ObstacleFieldConfig{}.arena ||
                             a.scene.max_speed != ObstacleFieldConfig{}.max_speed)) {
    char scene[128];
    std::snprintf(scene, sizeof scene, " (%d discs, %.1f m arena, %.2f m/s)", a.scene.count, a.scene.arena,
                  a.scene.max_speed);
    where += scene;
  }
  const eval::EvalResult r = eval::evaluate(*batch, controller, a.seed, batch->step_seconds());
  std::printf("%s", eval::format_eval(label + " on " + where + " (seed " + std::to_string(a.seed) + ")", r).c_str());
  if (a.proposals > 0) {
    long steps = 0;
    for (int len : r.lengths) steps += len;
    const long replaced = search_log->replaced_in(r);
    std::printf("  sample played     %ld of %ld steps (%.1f%%; else the policy's own action)\n", replaced, steps,
                100.0 * replaced / std::max(1L, steps));
  }
  std::printf("  eval wall time    %.2f s\n", r.seconds);
  nlohmann::json out = nlohmann::json::parse(eval::eval_json(label, r));
  if (a.quality) {
    eval::QualityEvalOptions qo;
    qo.episodes = a.episodes;
    qo.seed = a.seed;
    qo.click = click;
    // The obstacle task's episodes as the eval batch plays them (scene, sensor, level 10); on success the
    // arrival query plays, as the page's obstacle mode does (no braking, no goal presentation).
    const ObstacleEnvConfig scene = tasks::obstacle_env_config(options);
    if (env == "obstacles") {
      qo.click = ClickTargetRule{};
      qo.click.arrival.radius = scene.success_radius;
    }
    const eval::QualityEvalResult q =
        eval::evaluate_quality(eval::full_pose_env_maker(env, db, index, PlaneEnvConfig{}, scene),
                               played(std::make_shared<eval::SearchLog>()), qo);
    const MotionQuality data = captured_quality(db).report();
    const std::string who = a.controller.empty() ? "policy" : a.controller;
    std::printf("%s", format_quality_table({{who, &q.motion, &q.arrival},
                                            {"foot-locked", &q.shown, nullptr},
                                            {"data as captured", &data, nullptr}})
                          .c_str());
    std::printf("  quality wall time %.2f s (%.0f s after each success under the arrival rule)\n", q.seconds,
                qo.after_success);
    out["quality"] = nlohmann::json::parse(motion_quality_json(q.motion));
    out["quality_foot_lock"] = nlohmann::json::parse(motion_quality_json(q.shown));
    out["arrival"] = nlohmann::json::parse(arrival_summary_json(q.arrival));
    out["data_as_captured"] = nlohmann::json::parse(motion_quality_json(data));
  }
  if (!a.json.empty()) io::write_file_atomic(a.json, out.dump(2) + "\n");
}

mmrl::cli::Registrar reg("eval", [](CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate an ONNX policy, a run's checkpoint or a built-in controller on fixed episodes");
  cmd->add_option("--policy", a->policy, "ONNX policy file")->check(CLI::ExistingFile);
  cmd->add_option("--checkpoint", a->checkpoint,
                  "instead of an ONNX file: a run's checkpoint.pt, played by the trainer's network (libtorch)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--controller", a->controller, "built-in controller: baseline, or planner (obstacles; looks ahead in a copy of the env)");
  cmd->add_option("--planner-horizon", a->planner.horizon, "planner: steps simulated per candidate")
      ->capture_default_str()->check(mmrl::cli::in_range<int>(1, 1000))->group("Experiment tools");
  cmd->add_option("--planner-headings", a->planner.heading_offsets_deg, "planner: heading offsets from the goal bearing, degrees")
      ->delimiter(',')->check(mmrl::cli::in_range<float>(-360.0f, 360.0f))->group("Experiment tools");
  cmd->add_option("--planner-speeds", a->planner.speeds, "planner: speeds tried per heading, m/s")->delimiter(',')
      ->check(mmrl::cli::in_range<float>(0.0f, 20.0f))->group("Experiment tools");
  cmd->add_option("--planner-momentum", a->planner.momentum, "planner: bonus for keeping the current heading (m, < 1)")
      ->check(mmrl::cli::in_range<float>(0.0f, 0.999f))->group("Experiment tools");
  cmd->add_flag("--planner-static", a->planner.assume_static, "planner: simulate the obstacles as standing still")->group("Experiment tools");
  cmd->add_option("--planner-sight", a->planner.sight, "planner: only simulate obstacles within this many metres (0: all)")
      ->check(mmrl::cli::in_range<float>(0.0f, 1000.0f))->group("Experiment tools");
  cmd->add_option("--proposals", a->proposals,
                  "obstacles: search at run time among the action and K-1 samples around it: the action is played "
                  "if it survives a look-ahead of --planner-horizon steps, else the best-scoring sample "
                  "(--noise-seed seeds the samples)")->check(mmrl::cli::in_range<int>(0, 1024));
  cmd->add_option("--proposal-std", a->search.std_unit, "std of those samples, in units of each dim's half range")
      ->capture_default_str()->check(mmrl::cli::in_range<float>(0.0f, 10.0f));
  cmd->add_option("--episodes", a->episodes, "episodes")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000));
  cmd->add_option("--action-noise", a->action_noise,
                  "add Gaussian noise to every action: std in units of each dim's half range (the policy's unit space)")
      ->capture_default_str()->check(mmrl::cli::in_range<float>(0.0f, 10.0f))->group("Experiment tools");
  cmd->add_option("--noise-seed", a->noise_seed, "seed of the action noise")->capture_default_str()->check(mmrl::cli::any_seed())
      ->group("Experiment tools");
  cmd->add_option("--seed", a->seed, "episode seed (episode e starts from seed + e)")->capture_default_str()->check(mmrl::cli::any_seed());
  cmd->add_option("--env", a->env, "task (default: the policy's, else plane)");
  mmrl::cli::add_click_rule_options(cmd, &a->click, "Experiment tools");
  cmd->add_option("--obstacle-count", a->scene.count, "obstacles: discs in the scene (a policy's layout names the count it trained with)")
      ->capture_default_str()->check(mmrl::cli::in_range<int>(0, 10000))->group("Experiment tools");
  cmd->add_option("--arena", a->scene.arena, "obstacles: side of the square arena, metres (it holds the 10 m goal square)")
      ->capture_default_str()->check(mmrl::cli::in_range<float>(10.0f, 1000.0f))->group("Experiment tools");
  cmd->add_option("--obstacle-max-speed", a->scene.max_speed, "obstacles: disc speed at level 10, m/s")
      ->capture_default_str()->check(mmrl::cli::in_range<float>(0.0f, 100.0f))->group("Experiment tools");
  cmd->add_option("--db", a->db, "database file (default: synthesized seed 1, 4 min, mirrored; cached)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cmd->add_option("--json", a->json, "also write the figures as JSON here");
  cmd->add_flag("!--no-quality", a->quality, "skip the motion-quality report (a second pass with the full pose)");
  cmd->callback([a] { run_eval(*a); });
});

}  // namespace
