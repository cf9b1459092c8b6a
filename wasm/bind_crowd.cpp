// JS class Crowd (see wasm/API.md): many members stepped together, one call per frame for all of them.
#include <memory>
#include <stdexcept>

#include <emscripten/bind.h>

#include "shared/crowd/crowd.h"
#include "shared/pose/skinning.h"
#include "wasm/handles.h"
#include "wasm/inspection.h"
#include "wasm/js_arrays.h"
#include "wasm/js_error.h"

namespace mmrl::wasm {
namespace {

struct CrowdHandle {
  std::shared_ptr<const Database> db;
  std::shared_ptr<const SearchIndex> index;
  std::shared_ptr<Crowd> crowd;
  std::vector<float> scratch;
};

// options: {avoidance, footLock, spacing, goalMin, goalMax, horizon} (all optional)
CrowdHandle make(const DatabaseHandle& db, const IndexHandle& index, int members, double seed, const val& options) {
  return guard([&] {
    if (!db.db || !index.index) throw std::runtime_error("Crowd: database or index is empty");
    if (index.db != db.db) throw std::invalid_argument("Crowd: the index was built on another database");
    CrowdConfig c;
    auto opt = [&](const char* key, auto& field) {
      if (!options.isUndefined() && !options.isNull() && !options[key].isUndefined())
        field = options[key].as<std::decay_t<decltype(field)>>();
    };
    opt("avoidance", c.avoidance);
    opt("footLock", c.foot_lock);
    opt("spacing", c.spacing);
    opt("goalMin", c.goal_min);
    opt("goalMax", c.goal_max);
    opt("horizon", c.goal_horizon);
    return CrowdHandle{db.db, index.index, std::make_shared<Crowd>(*db.db, *index.index, members, seed_from_js(seed), c), {}};
  });
}

Crowd& get(const CrowdHandle& h) {
  if (!h.crowd) throw std::runtime_error("crowd is empty");
  return *h.crowd;
}

int size(const CrowdHandle& h) { return guard([&] { return get(h).size(); }); }
int observation_size(const CrowdHandle& h) { return guard([&] { return get(h).observation_size(); }); }
float half_extent(const CrowdHandle& h) { return guard([&] { return get(h).half_extent(); }); }
val idle(const CrowdHandle& h) {
  return guard([&] {
    const auto& i = get(h).idle();
    return view_of(i.data(), i.size());
  });
}
int idle_count(const CrowdHandle& h) { return guard([&] { return static_cast<int>(get(h).idle().size()); }); }
val observe_idle(CrowdHandle& h) {
  return guard([&] {
    Crowd& c = get(h);
    h.scratch.resize(c.idle().size() * c.observation_size());
    c.observe_idle(h.scratch.data());
    return view_of(h.scratch.data(), h.scratch.size());
  });
}
val baseline_idle(CrowdHandle& h) {
  return guard([&] {
    Crowd& c = get(h);
    h.scratch.resize(c.idle().size() * 12);
    c.baseline_idle(h.scratch.data());
    return view_of(h.scratch.data(), h.scratch.size());
  });
}
void act_idle(const CrowdHandle& h, const val& actions) {
  guard([&] {
    Crowd& c = get(h);
    const std::vector<float> a = floats_from_js(actions, static_cast<int>(c.idle().size()) * 12, "actions");
    c.act_idle(a.data());
  });
}
void play_frame(const CrowdHandle& h) { guard([&] { get(h).play_frame(); }); }
val skin(const CrowdHandle& h) {
  return guard([&] {
    const auto& s = get(h).skin();
    return view_of(s.data(), s.size());
  });
}
val roots(const CrowdHandle& h) {
  return guard([&] {
    const auto& r = get(h).roots();
    return view_of(r.data(), r.size());
  });
}
val goals(const CrowdHandle& h) {
  return guard([&] {
    Crowd& c = get(h);
    std::vector<float> g(2 * c.size());
    for (int i = 0; i < c.size(); ++i) g[2 * i] = c.goal(i).x(), g[2 * i + 1] = c.goal(i).z();
    return float32_copy(g.data(), g.size());
  });
}
val colliding(const CrowdHandle& h) {
  return guard([&] {
    Crowd& c = get(h);
    std::vector<uint8_t> out(c.size());
    for (int i = 0; i < c.size(); ++i) out[i] = c.colliding(i);
    return uint8_copy(out.data(), out.size());
  });
}
void set_goal(const CrowdHandle& h, int i, float x, float z) {
  guard([&] {
    if (i < 0 || i >= get(h).size()) throw std::out_of_range("Crowd.setGoal: member out of range");
    get(h).set_goal(i, x, z);
  });
}
void set_avoidance(const CrowdHandle& h, bool on) { guard([&] { get(h).set_avoidance(on); }); }
void set_foot_lock(const CrowdHandle& h, bool on) { guard([&] { get(h).set_foot_lock(on); }); }
void clear_stats(const CrowdHandle& h) { guard([&] { get(h).clear_stats(); }); }
val stats(const CrowdHandle& h) {
  return guard([&] {
    const CrowdStats& s = get(h).stats();
    val out = val::object();
    out.set("seconds", s.seconds);
    out.set("collisions", s.collisions);
    out.set("collisionsPerMinute", s.collisions_per_minute());
    out.set("collidingPairs", s.colliding_pairs);
    out.set("arrivals", s.arrivals);
    out.set("timeToTarget", s.time_to_target);
    out.set("steps", s.steps);
    double played = 0, shown = 0;
    int samples = 0;
    for (int i = 0; i < get(h).size(); ++i) {
      const DisplayPose& d = get(h).display(i);
      const int n = d.skate_shown().samples();
      played += d.skate_played().mean_cm_per_frame() * n, shown += d.skate_shown().mean_cm_per_frame() * n, samples += n;
    }
    out.set("footSkatePlayed", samples ? played / samples : 0.0);
    out.set("footSkateShown", samples ? shown / samples : 0.0);
    return out;
  });
}
// Steps member i started with a search (0: none yet); it changes when inspect() has something new.
int search_steps(const CrowdHandle& h, int i) {
  return guard([&] {
    if (i < 0 || i >= get(h).size()) throw std::out_of_range("Crowd.searchSteps: member out of range");
    const MemberSearch& s = get(h).last_search(i);
    return s.searched ? s.steps : 0;
  });
}

// Member i's last search for the inspector: {member, frame (its step's matched frame), playing (the frame
// playing now), rejected, steps, query, feature (the matched frame's 27 numbers), blocks (their cost per
// block), candidates, ghosts (posed where the member stands), root [x, z, yaw], goal [x, z]}.
// Throws before the member's first search.
val inspect(const CrowdHandle& h, int i, int k, int min_gap) {
  return guard([&] {
    const Crowd& c = get(h);
    if (i < 0 || i >= c.size()) throw std::out_of_range("Crowd.inspect: member out of range");
    const MemberSearch& s = c.last_search(i);
    if (!s.searched) throw std::logic_error("Crowd.inspect: this member has not searched yet");
    const Database& db = *h.db;
    const Matcher& m = c.member(i).matcher();
    val out = val::object();
    out.set("member", i);
    out.set("frame", s.frame);
    out.set("playing", m.frame());
    out.set("rejected", s.rejected);
    out.set("steps", s.steps);
    out.set("feature", float32_copy(db.feature(s.frame), feature::kDims));
    out.set("blocks", block_costs_of(s.query.data(), db.feature(s.frame)));
    set_inspection(out, db, c.display(i).rest(), s.query.data(), k, min_gap, m.root_rotation(), m.root_position());
    const float root[3] = {m.root_position().x(), m.root_position().z(), m.root_yaw()};
    out.set("root", float32_copy(root, 3));
    const float goal[2] = {c.goal(i).x(), c.goal(i).z()};
    out.set("goal", float32_copy(goal, 2));
    return out;
  });
}

float frame_seconds(const CrowdHandle& h) { return guard([&] { return get(h).frame_seconds(); }); }

}  // namespace
}  // namespace mmrl::wasm

EMSCRIPTEN_BINDINGS(mmrl_crowd) {
  using namespace emscripten;
  using namespace mmrl::wasm;
  class_<CrowdHandle>("Crowd")
      .constructor(&make)
      .function("size", &size)
      .function("observationSize", &observation_size)
      .function("halfExtent", &half_extent)
      .function("idle", &idle)
      .function("idleCount", &idle_count)
      .function("observeIdle", &observe_idle)
      .function("baselineIdle", &baseline_idle)
      .function("actIdle", &act_idle)
      .function("playFrame", &play_frame)
      .function("skin", &skin)
      .function("roots", &roots)
      .function("goals", &goals)
      .function("colliding", &colliding)
      .function("setGoal", &set_goal)
      .function("setAvoidance", &set_avoidance)
      .function("setFootLock", &set_foot_lock)
      .function("clearStats", &clear_stats)
      .function("stats", &stats)
      .function("searchSteps", &search_steps)
      .function("inspect", &inspect)
      .function("frameSeconds", &frame_seconds);
}
