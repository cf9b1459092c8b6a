// `mmrl fixture`: the reference the node (wasm) parity tests compare against. Builds the
// default database with a fixed seed, writes it beside a JSON of features, queries with
// their search results, a short matcher run and episodes of both tasks stepped frame by frame
// (the page's Character must play the same frames, events and outcome); optionally search timings on the same
// deterministic queries the wasm build times (shared/search/search_benchmark.h).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "shared/db/database_sources.h"
#include "shared/env/baseline.h"
#include "shared/env/obstacle_env.h"
#include "shared/env/plane_env.h"
#include "shared/io/atomic_file.h"
#include "shared/matcher/matcher.h"
#include "shared/search/search.h"
#include "shared/search/search_benchmark.h"

namespace {

struct Options {
  std::string out = "build/fixtures/core.json";
  uint64_t seed = 7;
  double minutes = 2.0;
  bool mirror = true;
  int feature_frames = 64;
  int queries = 64;
  int matcher_steps = 20;
  std::string bench_out;     // empty: no timing
  double bench_minutes = 10.0;
  int bench_queries = 300;
};

std::string hex_id(uint64_t id) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
  return buf;
}

nlohmann::json row(const float* v, int n) { return std::vector<float>(v, v + n); }

void write_json(const std::string& path, const nlohmann::json& j) {
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  mmrl::io::write_file_atomic(path, j.dump() + "\n");
}

// The matcher script the node test replays: reset, then each step search with the
// trajectory of a spread frame's feature and play 0.2 s in frames at 60 fps.
nlohmann::json matcher_run(const mmrl::Database& db, const mmrl::SearchIndex& index, int steps) {
  using namespace mmrl;
  MatcherConfig config;
  config.search_interval = 0.0f;
  config.full_pose = true;
  Matcher m(db, index, config);
  const int start = db.frames / 3;
  const float yaw = 0.5f;
  m.reset(start, Vec3(1.0f, 0.0f, -2.0f), yaw);
  nlohmann::json j;
  j["start_frame"] = start;
  j["start_position"] = {1.0, 0.0, -2.0};
  j["start_yaw"] = yaw;
  j["dt"] = 1.0 / 60.0;
  j["advances_per_step"] = 12;
  nlohmann::json trajectories = nlohmann::json::array(), frames = nlohmann::json::array(),
                 searched = nlohmann::json::array(), roots = nlohmann::json::array(), yaws = nlohmann::json::array(),
                 hips = nlohmann::json::array();
  for (int s = 0; s < steps; ++s) {
    const int src = static_cast<int>((static_cast<long long>(s) * 7919 + 13) % db.frames);
    const float* t = db.feature(src) + feature::kTrajectoryBegin;
    trajectories.push_back(row(t, feature::kTrajectoryDims));
    searched.push_back(m.search_and_transition(t).frame);
    for (int k = 0; k < 12; ++k) m.advance(1.0f / 60.0f);
    frames.push_back(m.frame());
    roots.push_back(row(m.root_position().data(), 3));
    yaws.push_back(m.root_yaw());
    hips.push_back(row(m.world_positions()[1].data(), 3));
  }
  j["trajectories"] = trajectories;
  j["searched_frames"] = searched;
  j["frames"] = frames;
  j["root_positions"] = roots;
  j["root_yaws"] = yaws;
  j["hip_positions"] = hips;
  return j;
}

// Episodes of the task env, as the trainer steps it (fast path, the env's own index): the actions
// (baseline towards the goal; one NaN action, which the env rejects), and per step every played
// frame with the root on the ground, and the StepInfo. The node test replays the actions through
// the wasm Character.
nlohmann::json episode_run(const mmrl::Database& db, const mmrl::SearchIndex& index, const std::string& task,
                           uint64_t seed, int max_steps) {
  using namespace mmrl;
  std::unique_ptr<Env> env;
  if (task == "plane") env = std::make_unique<PlaneEnv>(db, index);
  else env = std::make_unique<ObstacleEnv>(db, index);
  std::mt19937_64 rng(seed);
  env->reset(rng);
  Vec3 goal;
  env->target(goal);
  nlohmann::json j = {{"task", task},
                      {"seed", seed},
                      {"start_frame", env->matcher().frame()},
                      {"start_yaw", env->matcher().root_yaw()},
                      {"goal", {goal.x(), goal.z()}}};
  nlohmann::json actions = nlohmann::json::array(), steps = nlohmann::json::array();
  for (int s = 0; s < max_steps; ++s) {
    float a[ActionLayout::kSize];
    baseline_action(env->matcher(), goal, {}, a);
    if (s == 3) a[5] = std::nanf("");  // rejected: the frame playing keeps playing
    actions.push_back(row(a, ActionLayout::kSize));
    StepInfo info;
    float query[feature::kDims];
    SearchResult result;
    if (env->begin_step(a, query, info)) result = index.search(query);
    env->start_step(result, info);
    nlohmann::json frames = nlohmann::json::array(), roots = nlohmann::json::array();
    bool over = false;
    while (!over) {
      over = env->play_frame(info);
      frames.push_back(env->matcher().frame());
      roots.push_back({env->matcher().root_position().x(), env->matcher().root_position().z()});
    }
    steps.push_back({{"frames", frames}, {"roots", roots}, {"reward", info.reward}, {"done", info.done},
                     {"success", info.success}, {"collision", info.collision}, {"timeout", info.timeout},
                     {"hits", info.hits}, {"rejected", info.action_invalid}});
    if (info.done) break;
  }
  j["actions"] = actions;
  j["steps"] = steps;
  return j;
}

void run(const Options& o) {
  using namespace mmrl;
  if (o.feature_frames <= 0 || o.queries <= 0 || o.matcher_steps <= 0)
    throw std::invalid_argument("fixture: counts must be positive");
  const Database db = build_default_database(o.seed, o.minutes, o.mirror);
  const SearchIndex index(db);

  std::filesystem::path out(o.out);
  const std::string db_name = out.stem().string() + ".mmrldb";
  const std::filesystem::path db_path = out.parent_path() / db_name;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  save_database(db_path.string(), db);

  nlohmann::json j;
  j["seed"] = o.seed;
  j["minutes"] = o.minutes;
  j["mirror"] = o.mirror;
  j["db_file"] = db_name;  // beside the JSON
  j["db_id"] = hex_id(db.id);
  j["frames"] = db.frames;
  j["joints"] = db.joints();
  j["joint_names"] = db.skeleton.names;
  j["feature_mean"] = row(db.feature_mean.data(), feature::kDims);
  j["feature_scale"] = row(db.feature_scale.data(), feature::kDims);

  nlohmann::json ff = nlohmann::json::array(), fv = nlohmann::json::array();
  for (int i = 0; i < o.feature_frames; ++i) {
    const int f = static_cast<int>(static_cast<long long>(i) * (db.frames - 1) / std::max(1, o.feature_frames - 1));
    ff.push_back(f);
    fv.push_back(row(db.feature(f), feature::kDims));
  }
  j["feature_frames"] = ff;
  j["features"] = fv;

  const std::vector<float> q = realistic_queries(db, o.queries, o.seed);
  nlohmann::json qs = nlohmann::json::array(), ri = nlohmann::json::array(), rb = nlohmann::json::array();
  for (int i = 0; i < o.queries; ++i) {
    const float* qi = &q[static_cast<size_t>(i) * feature::kDims];
    const SearchResult a = index.search(qi), b = search_brute_force(db, qi);
    qs.push_back(row(qi, feature::kDims));
    ri.push_back({{"frame", a.frame}, {"cost", a.cost}});
    rb.push_back({{"frame", b.frame}, {"cost", b.cost}});
  }
  j["queries"] = qs;
  j["index_results"] = ri;
  j["brute_results"] = rb;
  j["matcher"] = matcher_run(db, index, o.matcher_steps);
  j["episodes"] = {episode_run(db, index, "plane", 3, 200), episode_run(db, index, "obstacles", 5, 300)};
  // And the first obstacle episode from seed 6 on that the baseline ends in a collision.
  for (uint64_t seed = 6; seed < 100; ++seed) {
    nlohmann::json ep = episode_run(db, index, "obstacles", seed, 300);
    if (ep["steps"].back()["collision"].get<bool>()) {
      j["episodes"].push_back(ep);
      break;
    }
  }
  write_json(o.out, j);
  std::printf("fixture: %s (+ %s): %d frames, %d joints, id %s\n", o.out.c_str(), db_path.string().c_str(), db.frames,
              db.joints(), hex_id(db.id).c_str());

  if (!o.bench_out.empty()) {
    const Database big = build_default_database(o.seed, o.bench_minutes, o.mirror);
    const SearchIndex big_index(big);
    const SearchTiming t = time_search(big, big_index, realistic_queries(big, o.bench_queries, 1));
    nlohmann::json b = {{"seed", o.seed}, {"minutes", o.bench_minutes}, {"mirror", o.mirror},
                        {"frames", big.frames}, {"db_id", hex_id(big.id)}, {"queries", t.queries},
                        {"query_seed", 1}, {"us_brute", t.brute_us}, {"us_index", t.index_us},
                        {"mismatches", t.mismatches}};
    write_json(o.bench_out, b);
    std::printf("fixture: native search on %d frames: brute %.1f us/query, index %.1f us/query -> %s\n", big.frames,
                t.brute_us, t.index_us, o.bench_out.c_str());
  }
}

mmrl::cli::Registrar reg("fixture", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("fixture", "Write the native reference the wasm parity tests compare against");
  c->add_option("--out", o->out, "JSON path; the database is written beside it as <stem>.mmrldb")->capture_default_str();
  c->add_option("--seed", o->seed, "Synthesizer seed")->capture_default_str()->check(mmrl::cli::any_seed());
  c->add_option("--minutes", o->minutes, "Minutes of synthesized motion")->capture_default_str()->check(mmrl::cli::in_range<double>(0.05, 120.0));
  c->add_option("--mirror", o->mirror, "Add mirrored clips")->capture_default_str();
  c->add_option("--frames", o->feature_frames, "Frames whose features are written")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000));
  c->add_option("--queries", o->queries, "Search queries written with their results")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000));
  c->add_option("--matcher-steps", o->matcher_steps, "Steps of the matcher run")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000));
  c->add_option("--bench-out", o->bench_out, "Also time search (brute, index) on a bigger database; JSON path");
  c->add_option("--bench-minutes", o->bench_minutes, "Minutes for the timing database")->capture_default_str()->check(mmrl::cli::in_range<double>(0.05, 600.0));
  c->add_option("--bench-queries", o->bench_queries, "Timed queries")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 1000000));
  c->callback([o] { run(*o); });
});

}  // namespace
