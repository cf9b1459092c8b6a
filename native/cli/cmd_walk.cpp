// `mmrl walk`: the matcher alone on a scripted walk (no RL): a Holden-style spring character
// goes forward, turns left 90 degrees, right 180 degrees, then stops; its predicted trajectory is
// the query's t. Prints one line per second.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "native/cli/commands.h"
#include "native/cli/option_ranges.h"
#include "shared/db/database_sources.h"
#include "shared/matcher/matcher.h"
#include "shared/matcher/spring.h"
#include "shared/matcher/trajectory_query.h"

namespace {

using mmrl::Quat;
using mmrl::Vec3;
constexpr float kPi = 3.14159265f;

struct Options {
  std::string db_path;
  double minutes = 3.0;
  uint64_t seed = 1;
  float speed = 1.4f;
  bool fast = false;
  float search_interval = 0.2f;
};

// The script: desired world facing (yaw) and speed at time t.
struct Desire {
  float yaw, speed;
};
Desire script(float t, float speed) {
  if (t < 3.0f) return {0.0f, speed};             // forward
  if (t < 6.0f) return {0.5f * kPi, speed};       // left 90
  if (t < 10.0f) return {-0.5f * kPi, speed};     // right 180
  return {-0.5f * kPi, 0.0f};                     // stop
}
constexpr float kScriptSeconds = 13.0f;

// Spring character: velocity and facing follow the desire with critically damped springs.
struct SpringCharacter {
  Vec3 velocity = Vec3::Zero(), acceleration = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Quat rotation = Quat::Identity();
  static constexpr float kVelocityHalflife = 0.27f, kRotationHalflife = 0.27f;

  void update(const Desire& d, float dt) {
    Vec3 position = Vec3::Zero();
    const Quat goal = mmrl::quat_from_heading(d.yaw);
    mmrl::velocity_spring_update(position, velocity, acceleration, goal * Vec3(0, 0, d.speed), kVelocityHalflife, dt);
    mmrl::rotation_spring_update(rotation, angular_velocity, goal, kRotationHalflife, dt);
  }
  // Future positions/facings at +20, +40, +60 frames starting from `root` (springs are exact for any dt).
  void predict(const Desire& d, const Vec3& root, Vec3 positions[3], Vec3 directions[3]) const {
    SpringCharacter s = *this;
    Vec3 p = root;
    const Quat goal = mmrl::quat_from_heading(d.yaw);
    for (int i = 0; i < 3; ++i) {
      const float dt = 20.0f / 60.0f;
      mmrl::velocity_spring_update(p, s.velocity, s.acceleration, goal * Vec3(0, 0, d.speed), kVelocityHalflife, dt);
      mmrl::rotation_spring_update(s.rotation, s.angular_velocity, goal, kRotationHalflife, dt);
      positions[i] = p;
      directions[i] = s.rotation * Vec3::UnitZ();
    }
  }
};

void run(const Options& o) {
  if (!(o.speed >= 0.0f) || !(o.search_interval > 0.0f))
    throw std::invalid_argument("walk: --speed must be >= 0 and --search-interval > 0");
  const auto t0 = std::chrono::steady_clock::now();
  const mmrl::Database db = o.db_path.empty() ? mmrl::build_default_database(o.seed, o.minutes, true)
                                              : mmrl::load_database(o.db_path);
  const mmrl::SearchIndex index(db);
  std::printf("database %d frames, %zu clips (%s), index %.2f MB, ready in %.2f s\n", db.frames, db.clip_names.size(),
              o.db_path.empty() ? "synthesized" : o.db_path.c_str(), index.bytes() / 1048576.0,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  mmrl::MatcherConfig config;
  config.search_interval = o.search_interval;
  config.full_pose = !o.fast;
  mmrl::Matcher m(db, index, config);
  int start = 0;
  while (start < db.frames && !db.searchable[start]) ++start;
  if (start == db.frames) throw std::runtime_error("walk: the database has no searchable frame");
  m.reset(start, Vec3::Zero(), 0.0f);

  SpringCharacter sim;
  const float dt = 1.0f / 60.0f;
  const int steps = static_cast<int>(kScriptSeconds * 60.0f + 0.5f);
  std::printf("%5s %7s %-24s %8s %8s %7s %6s %6s %6s %8s\n", "t(s)", "frame", "clip", "x", "z", "yaw", "speed",
              "search", "trans", "us/srch");
  Vec3 last_position = m.root_position();
  int last_searches = 0, last_transitions = 0;
  double last_search_s = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const float t = i * dt;
    const Desire d = script(t, o.speed);
    sim.update(d, dt);
    Vec3 positions[3], directions[3];
    sim.predict(d, m.root_position(), positions, directions);
    float traj[12];
    mmrl::trajectory_query(m, positions, directions, traj);
    m.set_trajectory(traj);
    m.advance(dt);
    if (i % 60 == 0) {
      const int searches = m.searches() - last_searches, transitions = m.transitions() - last_transitions;
      const double us = searches ? (m.search_seconds() - last_search_s) * 1e6 / searches : 0.0;
      const Vec3 p = m.root_position();
      const float speed = (p - last_position).norm();  // over the last second
      std::printf("%5.0f %7d %-24.24s %8.2f %8.2f %7.1f %6.2f %6d %6d %8.1f\n", t, m.frame(),
                  db.clip_names[db.clip_of(m.frame())].c_str(), p.x(), p.z(), m.root_yaw() * 180.0f / kPi, speed,
                  searches, transitions, us);
      last_position = p, last_searches = m.searches(), last_transitions = m.transitions();
      last_search_s = m.search_seconds();
    }
  }
  const float final_yaw = m.root_yaw() * 180.0f / kPi;
  std::printf("total: %d searches, %d transitions, %.1f us/search; final yaw %.1f deg (asked -90), %s path\n",
              m.searches(), m.transitions(), m.searches() ? m.search_seconds() * 1e6 / m.searches() : 0.0, final_yaw,
              o.fast ? "fast" : "full-pose");
}

mmrl::cli::Registrar reg("walk", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("walk", "Run the matcher on a scripted walk (forward, left 90, right 180, stop)");
  cmd->add_option("--db", o->db_path, "database file (default: synthesize one)")->check(CLI::ExistingFile);
  cmd->add_option("--minutes", o->minutes, "minutes to synthesize when no --db")->capture_default_str()->check(mmrl::cli::in_range<double>(0.05, 600.0));
  cmd->add_option("--seed", o->seed, "synthesizer seed")->capture_default_str()->check(mmrl::cli::any_seed());
  cmd->add_option("--speed", o->speed, "walking speed asked, m/s")->capture_default_str()->check(mmrl::cli::in_range<float>(0.0f, 10.0f));
  cmd->add_option("--search-interval", o->search_interval, "seconds between searches")->capture_default_str()->check(mmrl::cli::in_range<float>(0.01f, 10.0f));
  cmd->add_flag("--fast", o->fast, "fast path (root + frame only, no pose)");
  cmd->callback([o] { run(*o); });
});

}  // namespace
