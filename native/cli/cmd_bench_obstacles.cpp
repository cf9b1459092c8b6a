// `mmrl bench obstacles`: what the obstacle task adds per step — hash rebuild, sensor grid,
// obstacle motion + per-frame collision tests — and the whole step (batched search included)
// with 100 moving obstacles, one core, baseline actions.
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "native/cli/bench_app.h"
#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "native/tasks/run_database.h"
#include "shared/env/baseline.h"
#include "shared/env/obstacle_env.h"
#include "shared/env/plane_env.h"
#include "shared/env/vec_env.h"

namespace {

using namespace mmrl;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Options {
  int envs = 64, steps = 200, sensor_calls = 20000, level = 10;
  std::string db, cache = "runs/.cache";
};

// Steps/s of a VecEnv of `make`d envs with baseline actions (the controller's time excluded).
template <class Make>
double vec_steps_per_second(const SearchIndex& index, const Options& o, Make make, int* episodes) {
  std::vector<std::unique_ptr<Env>> envs;
  for (int i = 0; i < o.envs; ++i) envs.push_back(make());
  VecEnv vec(std::move(envs), index, 1);
  std::vector<float> obs(static_cast<size_t>(o.envs) * vec.observation_size()), actions(o.envs * 12);
  std::vector<StepInfo> infos(o.envs);
  vec.reset(obs.data());
  double env_seconds = 0;
  for (int t = 0; t < o.steps; ++t) {
    for (int i = 0; i < o.envs; ++i) {
      Vec3 goal;
      vec.env(i).target(goal);
      baseline_action(vec.env(i).matcher(), goal, BaselineConfig{}, &actions[i * 12]);
    }
    const auto t0 = Clock::now();
    vec.step(actions.data(), obs.data(), infos.data());
    env_seconds += seconds_since(t0);
  }
  *episodes = vec.episodes();
  return static_cast<double>(o.envs) * o.steps / env_seconds;
}

void run(const Options& o) {
  if (o.envs <= 0 || o.steps <= 0 || o.sensor_calls <= 0)
    throw std::invalid_argument("bench obstacles: --envs, --steps and --sensor-calls must be positive");
  const Database db = tasks::run_database(o.db, o.cache);
  const SearchIndex index(db);
  ObstacleEnvConfig config;
  config.level = o.level;
  std::printf("database     %d frames; %d obstacles (radius %.2f..%.2f m, arena %.0f m, level %d: speed x%.1f)\n",
              db.frames, config.field.count, config.field.radius_min, config.field.radius_max, config.field.arena,
              o.level, curriculum_level(o.level).speed_factor);

  // Parts, on one env over many random episodes.
  ObstacleEnv env(db, index, config);
  std::vector<float> out(config.sensor.size());
  std::mt19937_64 rng(3);
  double sensor_s = 0, hash_s = 0, motion_s = 0;
  float occupied = 0;
  ObstacleHash hash;
  const float dt = 1.0f / db.fps;
  const int frames_per_step = static_cast<int>(config.step_seconds * db.fps + 0.5f);
  for (int k = 0; k < o.sensor_calls; ++k) {
    if (k % 200 == 0) env.reset(rng);
    auto t0 = Clock::now();
    env.sense(out.data());
    sensor_s += seconds_since(t0);
    for (float v : out) occupied += v;
    std::vector<Obstacle> obs = env.obstacles();
    t0 = Clock::now();
    hash.build(obs, config.field.arena, config.hash_cell);
    hash_s += seconds_since(t0);
    t0 = Clock::now();
    bool hit = false;
    for (int f = 0; f < frames_per_step; ++f) {
      move_obstacles(obs, config.field.arena, dt);
      hit |= disc_overlaps_any(obs, Vec2(0.1f * f, 0.0f), config.character_radius);
    }
    motion_s += seconds_since(t0);
    if (hit) occupied += 0.0f;  // keep the loop's result alive
  }
  const double n = o.sensor_calls;
  std::printf("sensor       %8.2f us/call  (%dx%d cells of %.2f m, %dx%d subsamples; %.1f%% of cells occupied)\n",
              1e6 * sensor_s / n, config.sensor.cells, config.sensor.cells, config.sensor.cell_size,
              config.sensor.subsamples, config.sensor.subsamples, 100.0 * occupied / (n * config.sensor.size()));
  std::printf("hash build   %8.2f us/step\n", 1e6 * hash_s / n);
  std::printf("motion+hits  %8.2f us/step  (%d frames: move 100 discs, test the character disc)\n", 1e6 * motion_s / n,
              frames_per_step);

  int ep_obst = 0, ep_plane = 0;
  const double obst = vec_steps_per_second(index, o, [&] { return std::make_unique<ObstacleEnv>(db, index, config); },
                                           &ep_obst);
  const double plane = vec_steps_per_second(index, o, [&] { return std::make_unique<PlaneEnv>(db, index); }, &ep_plane);
  std::printf("env step     %8.0f steps/s per core, obstacles (%d envs x %d steps, batched search; %d episodes)\n", obst,
              o.envs, o.steps, ep_obst);
  std::printf("             %8.0f steps/s per core, plane task, same actions (%d episodes)\n", plane, ep_plane);
  std::printf("overhead     %8.2f us/step for obstacles over the plane task\n", 1e6 / obst - 1e6 / plane);
}

mmrl::cli::Registrar reg("bench", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* bench = mmrl::cli::bench_app(app);
  CLI::App* cmd = bench->add_subcommand("obstacles", "Obstacle task speed: sensor, hash, motion, steps/s per core");
  cmd->add_option("--envs", o->envs, "envs in the VecEnv")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 4096));
  cmd->add_option("--steps", o->steps, "VecEnv steps timed")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 10000000));
  cmd->add_option("--sensor-calls", o->sensor_calls, "sensor calls timed")->capture_default_str()->check(mmrl::cli::in_range<int>(1, 100000000));
  cmd->add_option("--level", o->level, "curriculum level (obstacle speed)")->capture_default_str()->check(mmrl::cli::in_range<int>(0, 10));
  cmd->add_option("--db", o->db, "database file (default: the training default, cached)")->check(CLI::ExistingFile);
  cmd->add_option("--cache", o->cache, "cache of the default database")->capture_default_str();
  cmd->callback([o] { run(*o); });
});

}  // namespace
