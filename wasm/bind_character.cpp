// JS class Character (see wasm/API.md): matcher + task env for the page.
#include <memory>
#include <stdexcept>

#include <emscripten/bind.h>

#include "shared/pose/skinning.h"
#include "wasm/character.h"
#include "wasm/handles.h"
#include "wasm/inspection.h"
#include "wasm/js_arrays.h"
#include "wasm/js_error.h"

namespace mmrl::wasm {
namespace {

struct CharacterHandle {
  std::shared_ptr<Character> ch;
};

CharacterHandle make(const DatabaseHandle& db, const IndexHandle& index, const std::string& mode, double seed) {
  return guard([&] {
    if (!db.db || !index.index) throw std::runtime_error("Character: database or index is empty");
    if (index.db != db.db) throw std::invalid_argument("Character: the index was built on another database");
    return CharacterHandle{std::make_shared<Character>(db.db, index.index, mode, seed_from_js(seed))};
  });
}

Character& get(const CharacterHandle& h) {
  if (!h.ch) throw std::runtime_error("character is empty");
  return *h.ch;
}

void reset(const CharacterHandle& h, double seed) { guard([&] { get(h).reset(seed_from_js(seed)); }); }
void continue_episode(const CharacterHandle& h, double seed) { guard([&] { get(h).continue_episode(seed_from_js(seed)); }); }
void continue_episode_to(const CharacterHandle& h, double seed, float x, float z) {
  guard([&] { get(h).continue_episode(seed_from_js(seed), x, z); });
}
void set_goal(const CharacterHandle& h, float x, float z) { guard([&] { get(h).set_goal(x, z); }); }
int observation_size(const CharacterHandle& h) { return guard([&] { return get(h).observation_layout().size(); }); }
std::string observation_layout(const CharacterHandle& h) {
  return guard([&] { return get(h).observation_layout().to_json(); });
}
val observe(const CharacterHandle& h) {
  return guard([&] {
    const auto& o = get(h).observe();
    return view_of(o.data(), o.size());
  });
}

val act(const CharacterHandle& h, const val& action) {
  return guard([&] {
    const std::vector<float> a = floats_from_js(action, ActionLayout::kSize, "action");
    const Character::ActResult r = get(h).act(a.data());
    val out = val::object();
    out.set("frame", r.frame);
    out.set("cost", r.cost);
    out.set("rejected", r.rejected);
    return out;
  });
}

val search_proposals(const CharacterHandle& h, const val& action, int proposals, float std_unit) {
  return guard([&] {
    const std::vector<float> a = floats_from_js(action, ActionLayout::kSize, "action");
    float played[ActionLayout::kSize];
    const int k = get(h).search_proposals(a.data(), proposals, std_unit, played);
    val out = val::object();
    out.set("action", float32_copy(played, ActionLayout::kSize));
    out.set("proposal", k);
    out.set("micros", get(h).last_lookahead_micros());
    return out;
  });
}

val baseline_action(const CharacterHandle& h) {
  return guard([&] {
    float a[ActionLayout::kSize];
    get(h).baseline_action(a);
    return float32_copy(a, ActionLayout::kSize);
  });
}

bool arrived(const CharacterHandle& h) { return guard([&] { return get(h).arrived(); }); }
bool stopping(const CharacterHandle& h) { return guard([&] { return get(h).stopping(); }); }
void set_policy_controller(const CharacterHandle& h, bool policy) { guard([&] { get(h).set_policy_controller(policy); }); }
val arrival_action(const CharacterHandle& h) {
  return guard([&] {
    float a[ActionLayout::kSize];
    get(h).arrival_action(a);
    return float32_copy(a, ActionLayout::kSize);
  });
}
// {present, radius, brakeSeconds}: the click rules (metres, seconds).
val click_rule(const CharacterHandle& h) {
  return guard([&] {
    const ClickTargetRule& r = get(h).click_rule();
    val out = val::object();
    out.set("present", r.present_distance);
    out.set("radius", r.arrival.radius);
    out.set("brakeSeconds", r.brake_seconds);
    return out;
  });
}
// {quality, arrival} of the run towards the target now (Character::quality_json), as an object.
val quality(const CharacterHandle& h) {
  return guard([&] { return val::global("JSON").call<val>("parse", get(h).quality_json()); });
}

val steering_action(const CharacterHandle& h, float vx, float vz, float fx, float fz) {
  return guard([&] {
    float a[ActionLayout::kSize];
    get(h).steering_action(vx, vz, fx, fz, a);
    return float32_copy(a, ActionLayout::kSize);
  });
}

val skin(const CharacterHandle& h) {
  return guard([&] {
    const auto& s = get(h).skin();
    return view_of(s.data(), s.size());
  });
}
void set_foot_lock(const CharacterHandle& h, bool on) { guard([&] { get(h).set_foot_lock(on); }); }
bool foot_lock(const CharacterHandle& h) { return guard([&] { return get(h).display().foot_lock(); }); }
val shown_positions(const CharacterHandle& h) {
  return guard([&] {
    const auto& p = get(h).display().positions();
    return view_of(p[0].data(), p.size() * 3);
  });
}

// {played, shown}: foot skate (cm per frame) of the animation as played and of the pose shown, and samples.
val foot_skate(const CharacterHandle& h) {
  return guard([&] {
    const DisplayPose& d = get(h).display();
    val out = val::object();
    out.set("played", d.skate_played().mean_cm_per_frame());
    out.set("shown", d.skate_shown().mean_cm_per_frame());
    out.set("samples", d.skate_shown().samples());
    return out;
  });
}
void clear_foot_skate(const CharacterHandle& h) { guard([&] { get(h).clear_foot_skate(); }); }

// {query, candidates: [{frame, cost, blocks}], ghosts: Float32Array k * joints * 12}
val inspect(const CharacterHandle& h, int k, int min_gap) {
  return guard([&] {
    const Character& ch = get(h);
    val out = val::object();
    set_inspection(out, ch.matcher().database(), ch.display().rest(), ch.last_query(), k, min_gap,
                   ch.matcher().root_rotation(), ch.matcher().root_position());
    return out;
  });
}

// Per-block costs of any frame against the last query (the frame playing, say).
val frame_blocks(const CharacterHandle& h, int frame) {
  return guard([&] {
    const Database& db = get(h).matcher().database();
    if (frame < 0 || frame >= db.frames) throw std::out_of_range("frameBlocks: frame out of range");
    return block_costs_of(get(h).last_query(), db.feature(frame));
  });
}

bool play_frame(const CharacterHandle& h) { return guard([&] { return get(h).play_frame(); }); }
bool stepping(const CharacterHandle& h) { return guard([&] { return get(h).stepping(); }); }
double frame_seconds(const CharacterHandle& h) { return guard([&] { return get(h).frame_seconds(); }); }

val positions(const CharacterHandle& h) {
  return guard([&] {
    const auto& p = get(h).matcher().world_positions();
    return view_of(p.empty() ? nullptr : p[0].data(), p.size() * 3);
  });
}
val rotations(const CharacterHandle& h) {
  return guard([&] {
    const auto& r = get(h).matcher().world_rotations();
    return view_of(r.empty() ? nullptr : r[0].coeffs().data(), r.size() * 4);
  });
}
val root_position(const CharacterHandle& h) {
  return guard([&] { return float32_copy(get(h).matcher().root_position().data(), 3); });
}
float root_yaw(const CharacterHandle& h) { return guard([&] { return get(h).matcher().root_yaw(); }); }
int frame(const CharacterHandle& h) { return guard([&] { return get(h).matcher().frame(); }); }
float speed(const CharacterHandle& h) { return guard([&] { return get(h).speed(); }); }
float goal_distance(const CharacterHandle& h) { return guard([&] { return get(h).goal_distance(); }); }
val goal(const CharacterHandle& h) {
  return guard([&] {
    const Vec3 g = get(h).goal();
    return float32_copy(g.data(), 3);
  });
}

val trajectory_world(const CharacterHandle& h, const val& action) {
  return guard([&] {
    const std::vector<float> a = floats_from_js(action, ActionLayout::kSize, "action");
    float out[12];
    get(h).trajectory_world(a.data(), out);
    return float32_copy(out, 12);
  });
}

val last_step(const CharacterHandle& h) {
  return guard([&] {
    const StepInfo& s = get(h).last_step();
    val out = val::object();
    out.set("reward", s.reward);
    out.set("done", s.done);
    out.set("success", s.success);
    out.set("collision", s.collision);
    out.set("timeout", s.timeout);
    out.set("hits", s.hits);
    out.set("rejected", s.action_invalid);
    out.set("steps", get(h).steps());
    return out;
  });
}

val obstacles(const CharacterHandle& h) {
  return guard([&] {
    const auto& o = get(h).obstacles();
    return view_of(o.data(), o.size());
  });
}
// The observation the step playing started from (a copy; empty before the episode's first act).
val step_observation(const CharacterHandle& h) {
  return guard([&] {
    const auto& o = get(h).step_observation();
    return float32_copy(o.data(), o.size());
  });
}

val xz(const Vec2& v) { return float32_copy(v.data(), 2); }

// What the policy senses this step: {planes: Float32Array(planes * cells * cells), the observation's sensor
// slice, plane 0 now then one per lookahead time; cells, cellSize, forwardOffset, lookahead (s), centres
// (Float32Array(2 * cells * cells): cell k's centre (x left, z forward) in the root frame), and the root
// frame the grid lies in: root, forward, left (world x, z)}; null before the episode's first act and
// in the plane task.
val step_sensor(const CharacterHandle& h) {
  return guard([&] {
    const Character& ch = get(h);
    const SensorConfig* c = ch.sensor_config();
    const auto& o = ch.step_observation();
    if (!c || o.empty()) return val::null();
    const ObservationLayout::Slice* slice = ch.observation_layout().find("sensor");
    if (!slice || slice->begin + c->size() > static_cast<int>(o.size()))
      throw std::logic_error("stepSensor: the observation has no sensor slice");
    const int begin = slice->begin;
    val out = val::object();
    out.set("planes", float32_copy(o.data() + begin, c->size()));
    out.set("cells", c->cells);
    out.set("cellSize", c->cell_size);
    out.set("forwardOffset", c->forward_offset);
    // Cell centres in the root frame from the core (sensor_cell_center), so the view never re-derives them.
    std::vector<float> centres;
    centres.reserve(static_cast<size_t>(2 * c->cells * c->cells));
    for (int row = 0; row < c->cells; ++row)
      for (int col = 0; col < c->cells; ++col) {
        const Vec2 p = sensor_cell_center(*c, row, col);
        centres.push_back(p.x());
        centres.push_back(p.y());
      }
    out.set("centres", float32_copy(centres.data(), centres.size()));
    out.set("lookahead", float32_copy(c->lookahead.data(), c->lookahead.size()));
    const ObstacleEnv::SensorFrame& f = ch.step_sensor_frame();
    out.set("root", xz(f.root));
    out.set("forward", xz(f.forward));
    out.set("left", xz(f.left));
    out.set("offset", begin);
    return out;
  });
}

void set_level(const CharacterHandle& h, int level) { guard([&] { get(h).set_level(level); }); }
double last_search_micros(const CharacterHandle& h) { return guard([&] { return get(h).last_search_micros(); }); }
std::string mode(const CharacterHandle& h) { return guard([&] { return get(h).mode(); }); }

}  // namespace
}  // namespace mmrl::wasm

EMSCRIPTEN_BINDINGS(mmrl_character) {
  using namespace emscripten;
  using namespace mmrl::wasm;
  class_<CharacterHandle>("Character")
      .constructor(&make)
      .function("reset", &reset)
      .function("continueEpisode", &continue_episode)
      .function("continueEpisodeTo", &continue_episode_to)
      .function("stepObservation", &step_observation)
      .function("stepSensor", &step_sensor)
      .function("setGoal", &set_goal)
      .function("observationSize", &observation_size)
      .function("observationLayout", &observation_layout)
      .function("observe", &observe)
      .function("act", &act)
      .function("searchProposals", &search_proposals)
      .function("baselineAction", &baseline_action)
      .function("steeringAction", &steering_action)
      .function("arrived", &arrived)
      .function("stopping", &stopping)
      .function("setPolicyController", &set_policy_controller)
      .function("arrivalAction", &arrival_action)
      .function("clickRule", &click_rule)
      .function("quality", &quality)
      .function("skin", &skin)
      .function("setFootLock", &set_foot_lock)
      .function("footLock", &foot_lock)
      .function("shownPositions", &shown_positions)
      .function("footSkate", &foot_skate)
      .function("clearFootSkate", &clear_foot_skate)
      .function("inspect", &inspect)
      .function("frameBlocks", &frame_blocks)
      .function("playFrame", &play_frame)
      .function("stepping", &stepping)
      .function("frameSeconds", &frame_seconds)
      .function("positions", &positions)
      .function("rotations", &rotations)
      .function("rootPosition", &root_position)
      .function("rootYaw", &root_yaw)
      .function("frame", &frame)
      .function("speed", &speed)
      .function("goalDistance", &goal_distance)
      .function("goal", &goal)
      .function("trajectoryWorld", &trajectory_world)
      .function("lastStep", &last_step)
      .function("obstacles", &obstacles)
      .function("setLevel", &set_level)
      .function("lastSearchMicros", &last_search_micros)
      .function("mode", &mode);
}
