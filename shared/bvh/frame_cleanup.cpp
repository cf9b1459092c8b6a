#include "shared/bvh/frame_cleanup.h"

#include <algorithm>
#include <cmath>

#include "shared/anim/kinematics.h"
#include "shared/anim/quat.h"

namespace mmrl {

namespace {

// A reference pose differs from the next frame by far more than the motion moves between frames.
// On CMU (cgspeed) T-poses the jump is 0.19-0.32 and 7-45x the steady step; ordinary first frames
// (cmu16, 30 fps walks and runs) reach 0.1 but at most 2.4x. The ratio decides; the floor keeps
// near-still clips (tiny steps) from flagging noise.
constexpr float kReferenceMinJump = 0.04f;  // pose_distance at least this...
constexpr float kReferenceRatio = 5.0f;     // ...and this many times the largest step in the next half second

bool row_is_zero(const BvhDocument& doc, int f) {
  const double* r = &doc.data[static_cast<size_t>(f) * doc.channel_count];
  for (int c = 0; c < doc.channel_count; ++c)
    if (std::abs(r[c]) > 1e-9) return false;
  return true;
}

bool rows_equal(const BvhDocument& doc, int a, int b) {
  const double* ra = &doc.data[static_cast<size_t>(a) * doc.channel_count];
  const double* rb = &doc.data[static_cast<size_t>(b) * doc.channel_count];
  for (int c = 0; c < doc.channel_count; ++c)
    if (std::abs(ra[c] - rb[c]) > 1e-9 * (1.0 + std::abs(ra[c]))) return false;
  return true;
}

}  // namespace

namespace {

std::vector<Vec3> body_positions(const Skeleton& s, const Vec3* local_p, const Quat* local_q) {
  const int J = s.size();
  std::vector<Vec3> p(local_p, local_p + J), wp(J);
  std::vector<Quat> q(local_q, local_q + J), wq(J);
  p[0].setZero();
  q[0] = Quat::Identity();
  forward_kinematics(s, p.data(), q.data(), wp.data(), wq.data());
  return wp;
}

float extent(const Skeleton& s) {
  std::vector<Quat> q(s.size(), Quat::Identity());
  float e = 0.0f;
  for (const Vec3& p : body_positions(s, s.offsets.data(), q.data())) e = std::max(e, p.norm());
  return e;
}

}  // namespace

float pose_distance(const Skeleton& skeleton, const Clip& clip, int a, int b) {
  const int J = skeleton.size();
  const float e = extent(skeleton);
  if (!(e > 0.0f)) return 0.0f;
  std::vector<Vec3> pa = body_positions(skeleton, &clip.positions[size_t(a) * J], &clip.rotations[size_t(a) * J]);
  std::vector<Vec3> pb = body_positions(skeleton, &clip.positions[size_t(b) * J], &clip.rotations[size_t(b) * J]);
  float sum = 0.0f;
  for (int j = 0; j < J; ++j) sum += (pa[j] - pb[j]).norm();
  return sum / (J * e);
}

FrameCleanup find_clean_frames(const BvhDocument& doc, const Skeleton& skeleton, const Clip& clip,
                               bool remove_reference, bool remove_broken) {
  const int F = doc.frames;
  FrameCleanup r;
  r.first = 0;
  r.last = F - 1;
  std::vector<char> zero(F, 0);
  int zeros = 0;
  for (int f = 0; f < F; ++f) zeros += zero[f] = row_is_zero(doc, f);
  if (zeros == F) std::fill(zero.begin(), zero.end(), 0);  // a clip of rest poses is data, not breakage

  auto next_good = [&](int f) {
    for (++f; f < F; ++f)
      if (!zero[f]) return f;
    return -1;
  };

  if (remove_reference) {
    int a = zero[0] ? next_good(0) : 0;
    int b = a < 0 ? -1 : next_good(a);
    if (a >= 0 && b >= 0) {
      const int window = std::max(3, static_cast<int>(clip.fps * 0.5f));
      float steady = 0.0f;
      int steps = 0;
      for (int f = b, g = next_good(b); g >= 0 && steps < window; f = g, g = next_good(g), ++steps)
        steady = std::max(steady, pose_distance(skeleton, clip, f, g));
      float jump = pose_distance(skeleton, clip, a, b);
      if (steps >= 2 && jump > kReferenceMinJump && jump > kReferenceRatio * steady) {
        r.dropped_reference = 1;
        r.first = a + 1;
      }
    }
  }

  if (!remove_broken) return r;
  while (r.first <= r.last && zero[r.first]) ++r.first;
  while (r.last >= r.first && zero[r.last]) --r.last;
  // Frozen ends: identical rows repeated; keep the last of a frozen start and the first of a frozen end,
  // unless the whole clip is one still pose.
  int s = r.first, e = r.last;
  while (s < e && rows_equal(doc, s, s + 1)) ++s;
  while (e > s && rows_equal(doc, e, e - 1)) --e;
  if (s < e) {
    r.first = s;
    r.last = e;
  }
  r.dropped_broken = r.first + (F - 1 - r.last) - r.dropped_reference;
  for (int f = r.first; f <= r.last; ++f)
    if (zero[f]) r.repaired.push_back(f);
  return r;
}

void repair_frames(Clip& clip, int joints, const std::vector<int>& frames) {
  if (frames.empty()) return;
  std::vector<char> bad(clip.frames, 0);
  for (int f : frames) bad[f] = 1;
  const size_t J = static_cast<size_t>(joints);
  for (int f : frames) {
    int a = f, b = f;
    while (a >= 0 && bad[a]) --a;
    while (b < clip.frames && bad[b]) ++b;
    if (a < 0) a = b;
    if (b >= clip.frames) b = a;
    if (a < 0 || b >= clip.frames) continue;  // no good frame at all
    float t = a == b ? 0.0f : static_cast<float>(f - a) / static_cast<float>(b - a);
    for (size_t j = 0; j < J; ++j) {
      clip.positions[f * J + j] = (1.0f - t) * clip.positions[a * J + j] + t * clip.positions[b * J + j];
      clip.rotations[f * J + j] = quat_slerp(clip.rotations[a * J + j], clip.rotations[b * J + j], t);
    }
  }
}

}  // namespace mmrl
