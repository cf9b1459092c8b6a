#include "shared/bvh/motion_repair.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shared/anim/kinematics.h"
#include "shared/anim/quat.h"

namespace mmrl {

namespace {

constexpr int kNeighbours = 3;  // steps on each side whose median velocity a step is compared with

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

float horizontal(const Vec3& v) { return std::hypot(v.x(), v.z()); }

// Joint positions relative to the root's position (the root's rotation stays in), every frame.
std::vector<Vec3> body_points(const Skeleton& s, const Clip& c) {
  const int J = s.size();
  std::vector<Vec3> out(static_cast<size_t>(c.frames) * J);
  std::vector<Quat> q(J);
  for (int f = 0; f < c.frames; ++f) {
    Vec3* p = &out[static_cast<size_t>(f) * J];
    clip_world_pose(s, c, f, p, q.data());
    const Vec3 root = p[0];
    for (int j = 0; j < J; ++j) p[j] -= root;
  }
  return out;
}

struct Steps {
  std::vector<float> speed;     // per step: largest point speed, m/s
  std::vector<float> jump;      // per step: largest distance of a point's velocity from its local median, m/s
  std::vector<Vec3> median;     // per step and point: the local median velocity (m/s)
};

// Velocities of P points over F frames (pts[f * P + k]) and how far each step is from the steps around it.
Steps step_velocities(const std::vector<Vec3>& pts, int P, int F, float fps) {
  Steps s;
  const int S = F - 1;
  std::vector<Vec3> v(static_cast<size_t>(S) * P);
  for (int f = 0; f < S; ++f)
    for (int k = 0; k < P; ++k)
      v[size_t(f) * P + k] = (pts[size_t(f + 1) * P + k] - pts[size_t(f) * P + k]) * fps;
  s.speed.assign(S, 0.0f);
  s.jump.assign(S, 0.0f);
  s.median.assign(static_cast<size_t>(S) * P, Vec3::Zero());
  std::vector<float> axis;
  for (int f = 0; f < S; ++f)
    for (int k = 0; k < P; ++k) {
      const Vec3& u = v[size_t(f) * P + k];
      Vec3 m = u;
      for (int a = 0; a < 3; ++a) {
        axis.clear();
        for (int g = std::max(0, f - kNeighbours); g <= std::min(S - 1, f + kNeighbours); ++g)
          if (g != f) axis.push_back(v[size_t(g) * P + k][a]);
        if (axis.empty()) continue;
        std::nth_element(axis.begin(), axis.begin() + axis.size() / 2, axis.end());
        m[a] = axis[axis.size() / 2];
      }
      s.median[size_t(f) * P + k] = m;
      s.speed[f] = std::max(s.speed[f], u.norm());
      s.jump[f] = std::max(s.jump[f], (u - m).norm());
    }
  return s;
}

// Root position (joint 0's translation): implausible steps become the local median step; later frames follow.
void repair_root(Clip& c, int J, int first_frame, const PlausibleMotion& l, RepairLog& log) {
  const int F = c.frames;
  if (F < 3) return;
  std::vector<Vec3> root(F);
  for (int f = 0; f < F; ++f) root[f] = c.positions[static_cast<size_t>(f) * J];
  const Steps st = step_velocities(root, 1, F, c.fps);
  std::vector<char> bad(F - 1, 0);
  std::vector<Vec3> step(F - 1);
  int bad_count = 0;
  for (int f = 0; f + 1 < F; ++f) {
    step[f] = root[f + 1] - root[f];
    bad_count += bad[f] = horizontal(step[f]) * c.fps > l.root_speed || std::abs(step[f].y()) * c.fps > l.root_vertical_speed ||
                          st.jump[f] > l.root_jump;
  }
  if (bad_count == 0) return;
  if (2 * bad_count > F - 1) {
    log.notes.push_back("root implausible in most frames: left as is (wrong units or frame time?)");
    return;
  }
  std::vector<Vec3> delta(F - 1, Vec3::Zero());
  for (int f = 0; f + 1 < F; ++f)
    if (bad[f]) delta[f] = step[f] - st.median[f] / c.fps;
  // Offsets per frame; the longest stretch between bad steps keeps its place.
  std::vector<Vec3> offset(F, Vec3::Zero());
  for (int f = 1; f < F; ++f) offset[f] = offset[f - 1] + delta[f - 1];
  int best_start = 0, best_len = 0;
  for (int a = 0; a < F;) {
    int b = a;
    while (b + 1 < F && !bad[b]) ++b;
    if (b - a + 1 > best_len) best_len = b - a + 1, best_start = a;
    a = b + 1;
  }
  const Vec3 keep = offset[best_start];
  for (int f = 0; f < F; ++f) c.positions[static_cast<size_t>(f) * J] -= offset[f] - keep;

  // Notes: jumps that cancel within 2 s are a pop or a run of corrupt positions; the rest are teleports.
  const int window = std::max(1, static_cast<int>(std::lround(2.0f * c.fps)));
  for (int f = 0; f + 1 < F; ++f) {
    if (!bad[f]) continue;
    ++log.root_jumps;
    Vec3 sum = delta[f];
    int g = f;
    for (int h = f + 1; h + 1 < F && h <= f + window; ++h)
      if (bad[h]) {
        const Vec3 s2 = sum + delta[h];
        if (s2.norm() < 0.25f * std::max(sum.norm(), delta[h].norm())) {
          g = h;
          break;
        }
        sum = s2;
      }
    const float speed = std::max(horizontal(step[f]), std::abs(step[f].y())) * c.fps;
    if (g == f + 1) {
      log.notes.push_back(fmt("frame %.0f: root popped %.2f m (%.1f m/s); root path repaired", first_frame + f + 1,
                              delta[f].norm(), speed));
    } else if (g > f) {
      log.notes.push_back(fmt("frames %.0f-%.0f: root jumped %.2f m (%.1f m/s) and back; root path repaired",
                              first_frame + f + 1, first_frame + g, delta[f].norm(), speed));
    } else {
      log.notes.push_back(fmt("frame %.0f: root teleported %.2f m (%.1f m/s); the path is stitched there",
                              first_frame + f + 1, delta[f].norm(), speed));
    }
    for (int h = f + 1; h <= g; ++h) log.root_jumps += bad[h];
    f = std::max(f, g);
  }
}

// Frames a+1 .. b-1 from a and b, for the joints whose rotation jumps into or out of the stretch far more
// than it turns between the frames around it (the ones that popped: a finger's Euler flip or a limb held
// through a marker dropout is mended without smoothing the body around it); root translation kept.
// Returns the names of the joints interpolated.
std::string interpolate_pose(const Skeleton& s, Clip& c, int a, int b) {
  const int J = s.size(), F = c.frames;
  auto q = [&](int f, int j) -> const Quat& { return c.rotations[static_cast<size_t>(f) * J + j]; };
  auto turn = [&](int f, int j) { return q(f, j).angularDistance(q(f + 1, j)); };  // step f -> f+1, radians
  std::vector<float> jump(J, 0.0f);
  std::vector<float> around;
  for (int j = 0; j < J; ++j) {
    around.clear();
    for (int g = std::max(0, a - kNeighbours); g < a; ++g) around.push_back(turn(g, j));
    for (int g = b; g < std::min(F - 1, b + kNeighbours); ++g) around.push_back(turn(g, j));
    float typical = 0.0f;
    if (!around.empty()) {
      std::nth_element(around.begin(), around.begin() + around.size() / 2, around.end());
      typical = around[around.size() / 2];
    }
    jump[j] = std::max(turn(a, j), turn(b - 1, j)) - typical;
  }
  const float worst = *std::max_element(jump.begin(), jump.end());
  constexpr float kPopAngle = 0.09f;  // radians in one step beyond the usual turn: 5 degrees
  std::string names;
  int count = 0;
  for (int j = 0; j < J; ++j) {
    const bool popped = worst < kPopAngle || jump[j] > std::max(kPopAngle, 0.25f * worst);
    if (!popped) continue;
    if (++count <= 3) names += (names.empty() ? "" : ", ") + s.names[j];
    for (int f = a + 1; f < b; ++f) {
      const float t = static_cast<float>(f - a) / static_cast<float>(b - a);
      const size_t i = static_cast<size_t>(f) * J + j, ia = static_cast<size_t>(a) * J + j, ib = static_cast<size_t>(b) * J + j;
      c.rotations[i] = quat_slerp(c.rotations[ia], c.rotations[ib], t);
      if (j > 0) c.positions[i] = (1.0f - t) * c.positions[ia] + t * c.positions[ib];
    }
  }
  if (count > 3) names += " and " + std::to_string(count - 3) + " more";
  return names;
}

void cut_to(Clip& c, int J, int first, int last) {
  const size_t a = static_cast<size_t>(first) * J, b = static_cast<size_t>(last + 1) * J;
  c.positions = std::vector<Vec3>(c.positions.begin() + a, c.positions.begin() + b);
  c.rotations = std::vector<Quat>(c.rotations.begin() + a, c.rotations.begin() + b);
  c.frames = last - first + 1;
}

// Largest joint displacement between frames a and b (metres).
float pose_gap(const std::vector<Vec3>& pts, int J, int a, int b) {
  float m = 0;
  for (int j = 0; j < J; ++j)
    m = std::max(m, (pts[static_cast<size_t>(b) * J + j] - pts[static_cast<size_t>(a) * J + j]).norm());
  return m;
}

void repair_pose(const Skeleton& s, Clip& c, int first_frame, const PlausibleMotion& l, RepairLog& log) {
  const int F = c.frames, J = s.size();
  if (F < 4) return;
  const std::vector<Vec3> pts = body_points(s, c);
  const Steps st = step_velocities(pts, J, F, c.fps);
  std::vector<char> bad(F - 1, 0);
  for (int f = 0; f + 1 < F; ++f) bad[f] = st.speed[f] > l.joint_speed || st.jump[f] > l.joint_jump;
  const int window = std::max(2, static_cast<int>(std::lround(l.max_repair_seconds * c.fps)));
  std::vector<int> cuts;  // a cut between frame f and f+1
  for (int f = 0; f + 1 < F; ++f) {
    if (!bad[f]) continue;
    // A pop: the jump out (step f) and the jump back (step g), with frame f and frame g+1 close enough for
    // the time between them.
    int back = -1;
    for (int g = f + 1; g + 1 < F && g - f <= window && back < 0; ++g)
      if (bad[g] && pose_gap(pts, J, f, g + 1) * c.fps / static_cast<float>(g + 1 - f) <= l.joint_jump) back = g + 1;
    if (back > 0) {
      const std::string joints = interpolate_pose(s, c, f, back);
      log.frames_interpolated += back - f - 1;
      log.notes.push_back((back - f == 2 ? fmt("frame %.0f: pose popped (%.1f m/s); interpolated ", first_frame + f + 1,
                                               st.speed[f])
                                         : fmt("frames %.0f-%.0f: pose jumped (%.1f m/s) and back; interpolated ",
                                               first_frame + f + 1, first_frame + back - 1, st.speed[f])) +
                          joints);
      f = back - 1;
      continue;
    }
    cuts.push_back(f);
    if (f == 0)
      log.notes.push_back(fmt("frame %.0f: pose jumped (%.1f m/s) into the clip; cut", first_frame, st.speed[f]));
    else if (f + 2 == F)
      log.notes.push_back(fmt("frame %.0f: pose jumped (%.1f m/s) out of the clip; cut", first_frame + f + 1, st.speed[f]));
    else
      log.notes.push_back(fmt("frame %.0f: pose jumped %.2f m (%.1f m/s) and stayed; the clip is cut there",
                              first_frame + f + 1, pose_gap(pts, J, f, f + 1), st.speed[f]));
  }
  if (cuts.empty()) return;
  int best_a = 0, best_b = -1, a = 0;
  cuts.push_back(F - 1);
  for (int cut : cuts) {
    if (cut - a > best_b - best_a) best_a = a, best_b = cut;
    a = cut + 1;
  }
  const int cut_frames = F - (best_b - best_a + 1);
  log.frames_cut += cut_frames;
  if (cuts.size() > 2 || (best_a != 1 && best_b != F - 2))
    log.notes.push_back(fmt("kept file frames %.0f-%.0f, the longest stretch without a jump (%.0f frames cut)",
                            first_frame + best_a, first_frame + best_b, cut_frames));
  cut_to(c, J, best_a, best_b);
}

}  // namespace

RepairLog repair_implausible_motion(const Skeleton& skeleton, Clip& clip, int first_frame, const PlausibleMotion& limits) {
  RepairLog log;
  const int J = skeleton.size();
  repair_root(clip, J, first_frame, limits, log);
  repair_pose(skeleton, clip, first_frame, limits, log);
  return log;
}

MotionSpeeds peak_speeds(const Skeleton& skeleton, const Clip& clip) {
  MotionSpeeds m;
  const int J = skeleton.size();
  const std::vector<Vec3> pts = body_points(skeleton, clip);
  for (int f = 0; f + 1 < clip.frames; ++f) {
    const Vec3 step = clip.positions[static_cast<size_t>(f + 1) * J] - clip.positions[static_cast<size_t>(f) * J];
    const float h = horizontal(step) * clip.fps, v = std::abs(step.y()) * clip.fps;
    if (h > m.root) m.root = h, m.root_frame = f;
    m.root_vertical = std::max(m.root_vertical, v);
    const float j = pose_gap(pts, J, f, f + 1) * clip.fps;
    if (j > m.joint) m.joint = j, m.joint_frame = f;
  }
  return m;
}

}  // namespace mmrl
