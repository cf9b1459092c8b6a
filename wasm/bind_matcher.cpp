// JS class Matcher: the bare motion-matching controller (the parity tests drive it step by step).
#include <cmath>
#include <memory>
#include <stdexcept>

#include <emscripten/bind.h>

#include "shared/matcher/matcher.h"
#include "wasm/handles.h"
#include "wasm/js_arrays.h"
#include "wasm/js_error.h"

namespace mmrl::wasm {
namespace {

struct MatcherHandle {
  IndexHandle index;
  std::shared_ptr<Matcher> matcher;
};

MatcherHandle make_matcher(const IndexHandle& index, bool full_pose) {
  return guard([&] {
    if (!index.index) throw std::runtime_error("Matcher: search index is empty");
    MatcherConfig config;
    config.search_interval = 0.0f;  // searches only when asked: the caller decides
    config.full_pose = full_pose;
    return MatcherHandle{index, std::make_shared<Matcher>(*index.db, *index.index, config)};
  });
}

Matcher& get(const MatcherHandle& h) {
  if (!h.matcher) throw std::runtime_error("matcher is empty");
  return *h.matcher;
}

void reset(const MatcherHandle& h, int frame, float x, float y, float z, float yaw) {
  guard([&] {
    if (frame < 0 || frame >= h.index.db->frames) throw std::out_of_range("Matcher.reset: frame out of range");
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(yaw))
      throw std::invalid_argument("Matcher.reset: position and yaw must be finite");
    get(h).reset(frame, Vec3(x, y, z), yaw);
  });
}

val search_and_transition(const MatcherHandle& h, const val& trajectory) {
  return guard([&] {
    const std::vector<float> t = floats_from_js(trajectory, feature::kTrajectoryDims, "trajectory");
    const SearchResult r = get(h).search_and_transition(t.data());
    val out = val::object();
    out.set("frame", r.frame);
    out.set("cost", r.cost);
    return out;
  });
}

val build_query(const MatcherHandle& h, const val& trajectory) {
  return guard([&] {
    const std::vector<float> t = floats_from_js(trajectory, feature::kTrajectoryDims, "trajectory");
    float q[feature::kDims];
    get(h).build_query(t.data(), q);
    return float32_copy(q, feature::kDims);
  });
}

void transition_to(const MatcherHandle& h, int frame) {
  guard([&] {
    if (frame < 0 || frame >= h.index.db->frames) throw std::out_of_range("Matcher.transitionTo: frame out of range");
    get(h).transition_to(frame);
  });
}

void advance(const MatcherHandle& h, float dt) {
  guard([&] {
    if (!(dt >= 0.0f) || dt > 10.0f) throw std::invalid_argument("Matcher.advance: dt must be in [0, 10] seconds");
    get(h).advance(dt);
  });
}

int frame(const MatcherHandle& h) { return guard([&] { return get(h).frame(); }); }
float root_yaw(const MatcherHandle& h) { return guard([&] { return get(h).root_yaw(); }); }
val root_position(const MatcherHandle& h) {
  return guard([&] { return float32_copy(get(h).root_position().data(), 3); });
}
val positions(const MatcherHandle& h) {
  return guard([&] {
    const auto& p = get(h).world_positions();
    return view_of(p.empty() ? nullptr : p[0].data(), p.size() * 3);
  });
}
val rotations(const MatcherHandle& h) {
  return guard([&] {
    const auto& r = get(h).world_rotations();
    return view_of(r.empty() ? nullptr : r[0].coeffs().data(), r.size() * 4);
  });
}
int searches(const MatcherHandle& h) { return guard([&] { return get(h).searches(); }); }
int transitions(const MatcherHandle& h) { return guard([&] { return get(h).transitions(); }); }

}  // namespace
}  // namespace mmrl::wasm

EMSCRIPTEN_BINDINGS(mmrl_matcher) {
  using namespace emscripten;
  using namespace mmrl::wasm;
  class_<MatcherHandle>("Matcher")
      .constructor(&make_matcher)
      .function("reset", &reset)
      .function("buildQuery", &build_query)
      .function("searchAndTransition", &search_and_transition)
      .function("transitionTo", &transition_to)
      .function("advance", &advance)
      .function("frame", &frame)
      .function("rootYaw", &root_yaw)
      .function("rootPosition", &root_position)
      .function("positions", &positions)
      .function("rotations", &rotations)
      .function("searches", &searches)
      .function("transitions", &transitions);
}
