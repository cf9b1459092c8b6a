#include "shared/bvh/retarget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/anim/kinematics.h"
#include "shared/bvh/units_axes.h"

namespace mmrl {

namespace {

std::vector<Vec3> rest_world(const Skeleton& s) {
  std::vector<Quat> q(s.size(), Quat::Identity()), wq(s.size());
  std::vector<Vec3> wp(s.size());
  forward_kinematics(s, s.offsets.data(), q.data(), wp.data(), wq.data());
  return wp;
}

bool is_ancestor(const Skeleton& s, int a, int j) {
  for (int p = j >= 0 ? s.parents[j] : -1; p >= 0; p = s.parents[p])
    if (p == a) return true;
  return false;
}

// Orthonormal frame with y along `up` and x along `side` (made perpendicular); false if degenerate.
bool frame(const Vec3& up, const Vec3& side, Eigen::Matrix3f& m) {
  if (up.norm() < 1e-6f) return false;
  Vec3 y = up.normalized();
  Vec3 x = side - side.dot(y) * y;
  if (x.norm() < 1e-6f) return false;
  x.normalize();
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = x.cross(y);
  return true;
}

float clamped_acos(float x) { return std::acos(std::max(-1.0f, std::min(1.0f, x))); }

// Two-bone IK in world space (after Holden's ik_two_bone): bends the chain upper -> knee -> foot so that the
// foot reaches `target`, keeping the knee in its plane, and rewrites the three joints' local rotations so the
// foot keeps its world rotation. lp/lq: the target's local pose; wp/wq: its world pose (FK of lp/lq).
void leg_ik(const Skeleton& s, int upper, int knee, int foot, const Vec3& target, const Vec3& forward,
            const std::vector<Vec3>& wp, const std::vector<Quat>& wq, Quat* lq) {
  const Vec3 a = wp[upper], b = wp[knee], c = wp[foot];
  const float lab = (b - a).norm(), lcb = (c - b).norm();
  if (lab < 1e-6f || lcb < 1e-6f || (c - a).norm() < 1e-6f) return;
  Vec3 t = target;
  const float reach = 0.999f * (lab + lcb);
  if ((t - a).norm() > reach) t = a + reach * (t - a).normalized();
  const float lat = std::max((t - a).norm(), 1e-4f);
  Vec3 axis = (c - a).cross(b - a);
  if (axis.norm() < 1e-6f) axis = (c - a).cross(forward);  // straight leg: the knee bends forward
  if (axis.norm() < 1e-6f) return;
  axis.normalize();
  const float ac_ab_0 = clamped_acos((c - a).normalized().dot((b - a).normalized()));
  const float ba_bc_0 = clamped_acos((a - b).normalized().dot((c - b).normalized()));
  const float ac_ab_1 = clamped_acos((lab * lab + lat * lat - lcb * lcb) / (2.0f * lab * lat));
  const float ba_bc_1 = clamped_acos((lab * lab + lcb * lcb - lat * lat) / (2.0f * lab * lcb));
  const Quat r0(Eigen::AngleAxisf(ac_ab_1 - ac_ab_0, axis));
  const Quat r1(Eigen::AngleAxisf(ba_bc_1 - ba_bc_0, axis));
  const Quat r2 = Quat::FromTwoVectors(c - a, t - a);
  const Quat upper_turn = (r2 * r0).normalized(), knee_turn = (r2 * r0 * r1).normalized();
  const int pu = s.parents[upper], pk = s.parents[knee], pf = s.parents[foot];
  const Quat parent_upper = pu >= 0 ? wq[pu] : Quat::Identity();
  // Joints between upper and knee, and between knee and foot, turn rigidly with the one above them.
  lq[upper] = (parent_upper.conjugate() * upper_turn * wq[upper]).normalized();
  lq[knee] = ((upper_turn * wq[pk]).conjugate() * knee_turn * wq[knee]).normalized();
  lq[foot] = ((knee_turn * wq[pf]).conjugate() * wq[foot]).normalized();
}

void require_roles(const RoleMap& r, const char* which) {
  for (int j : {r.hips, r.left_upper_leg, r.left_knee, r.left_foot, r.right_upper_leg, r.right_knee, r.right_foot})
    if (j < 0)
      throw std::invalid_argument(std::string("retarget: the ") + which +
                                  " rig lacks a leg or hips role (" + r.missing() + ")");
}

}  // namespace

bool same_rig(const Skeleton& a, const Skeleton& b, float tolerance) {
  if (a.names != b.names || a.parents != b.parents) return false;
  for (int j = 0; j < a.size(); ++j)
    if ((a.offsets[j] - b.offsets[j]).norm() > tolerance) return false;
  return true;
}

Retargeter::Retargeter(const Skeleton& source, const RoleMap& sr, const Skeleton& target, const RoleMap& tr,
                       bool foot_ik)
    : source_(source), target_(target), foot_ik_(foot_ik), source_roles_(sr), target_roles_(tr) {
  require_roles(sr, "source");
  require_roles(tr, "target");
  const int T = target.size();
  source_hips_ = sr.hips;
  target_hips_ = tr.hips;
  scale_ = static_cast<float>(leg_length(target, tr) / leg_length(source, sr));
  if (!(scale_ > 0.0f) || !std::isfinite(scale_)) throw std::invalid_argument("retarget: a leg chain has no length");

  // Roles first (a toe that is really the foot, or a spine that is also the chest, maps once), then names.
  source_of_.assign(T, -1);
  std::vector<char> used(source.size(), 0);
  auto map = [&](int t, int s) {
    if (t < 0 || s < 0 || source_of_[t] >= 0 || used[s]) return;
    source_of_[t] = s;
    used[s] = 1;
  };
  map(tr.chest, sr.chest);  // before spine: where the neck and arms hang is what the upper body follows
  for (int RoleMap::*f : role_fields()) {
    if (f == &RoleMap::left_toe && (tr.left_toe == tr.left_foot || sr.left_toe == sr.left_foot)) continue;
    if (f == &RoleMap::right_toe && (tr.right_toe == tr.right_foot || sr.right_toe == sr.right_foot)) continue;
    map(tr.*f, sr.*f);
  }
  for (int t = 0; t < T; ++t) map(t, source.find(target.names[t]));

  // Rest-pose alignment, parents first.
  const std::vector<Vec3> ws = rest_world(source), wt = rest_world(target);
  align_.assign(T, Quat::Identity());
  auto side = [](const std::vector<Vec3>& w, int l, int r) { return l >= 0 && r >= 0 ? Vec3(w[l] - w[r]) : Vec3::Zero(); };
  auto pick = [](int a, int b) { return a >= 0 ? a : b; };
  for (int t = 0; t < T; ++t) {
    Quat parent = Quat::Identity();
    for (int p = target.parents[t]; p >= 0; p = target.parents[p])
      if (source_of_[p] >= 0) {
        parent = align_[p];
        break;
      }
    const int s = source_of_[t];
    if (s < 0) {
      align_[t] = parent;
      continue;
    }
    // Hips, spine and chest: a whole frame (up to the body above, across to the legs or arms).
    const bool torso = t == tr.hips || t == tr.spine || t == tr.chest;
    if (torso) {
      Vec3 up_t = Vec3::Zero(), up_s = Vec3::Zero();
      for (int RoleMap::*f : {&RoleMap::chest, &RoleMap::spine, &RoleMap::neck, &RoleMap::head}) {
        const int ct = tr.*f, cs = sr.*f;
        if (ct >= 0 && cs >= 0 && is_ancestor(target, t, ct) && is_ancestor(source, s, cs)) {
          up_t = wt[ct] - wt[t], up_s = ws[cs] - ws[s];
          break;
        }
      }
      Vec3 side_t = t == tr.hips ? side(wt, tr.left_upper_leg, tr.right_upper_leg)
                                 : side(wt, pick(tr.left_arm, tr.left_shoulder), pick(tr.right_arm, tr.right_shoulder));
      Vec3 side_s = t == tr.hips ? side(ws, sr.left_upper_leg, sr.right_upper_leg)
                                 : side(ws, pick(sr.left_arm, sr.left_shoulder), pick(sr.right_arm, sr.right_shoulder));
      if (side_t.norm() < 1e-6f || side_s.norm() < 1e-6f)
        side_t = side(wt, tr.left_upper_leg, tr.right_upper_leg), side_s = side(ws, sr.left_upper_leg, sr.right_upper_leg);
      Eigen::Matrix3f ft, fs;
      if (frame(up_t, side_t, ft) && frame(up_s, side_s, fs)) {
        align_[t] = Quat(Eigen::Matrix3f(fs * ft.transpose())).normalized();
        continue;
      }
    }
    // Limbs: the bone towards the first mapped descendant turns onto the source's, starting from the
    // parent's alignment (so the twist follows the body).
    align_[t] = parent;
    for (int c = t + 1; c < T; ++c) {
      if (source_of_[c] < 0 || !is_ancestor(target, t, c) || !is_ancestor(source, s, source_of_[c])) continue;
      const Vec3 dt = parent * (wt[c] - wt[t]), ds = ws[source_of_[c]] - ws[s];
      if (dt.norm() > 1e-6f && ds.norm() > 1e-6f)
        align_[t] = (Quat::FromTwoVectors(dt, ds) * parent).normalized();
      break;
    }
  }
}

int Retargeter::mapped_joints() const {
  return static_cast<int>(std::count_if(source_of_.begin(), source_of_.end(), [](int s) { return s >= 0; }));
}

Clip Retargeter::retarget(const Clip& clip) const {
  const int S = source_.size(), T = target_.size(), F = clip.frames;
  if (clip.positions.size() != static_cast<size_t>(F) * S || clip.rotations.size() != clip.positions.size())
    throw std::invalid_argument("retarget: clip '" + clip.name + "' does not match the source skeleton");
  Clip out;
  out.name = clip.name;
  out.fps = clip.fps;
  out.frames = F;
  out.positions.resize(static_cast<size_t>(F) * T);
  out.rotations.resize(static_cast<size_t>(F) * T);
  std::vector<Vec3> SP(static_cast<size_t>(F) * S), tp(T);
  std::vector<Quat> SQ(static_cast<size_t>(F) * S), tq(T);
  for (int f = 0; f < F; ++f) clip_world_pose(source_, clip, f, &SP[size_t(f) * S], &SQ[size_t(f) * S]);
  const RoleMap& sr = source_roles_;
  const RoleMap& r = target_roles_;
  for (int f = 0; f < F; ++f) {
    const Vec3* sp = &SP[size_t(f) * S];
    const Quat* sq = &SQ[size_t(f) * S];
    Vec3* lp = &out.positions[static_cast<size_t>(f) * T];
    Quat* lq = &out.rotations[static_cast<size_t>(f) * T];
    for (int t = 0; t < T; ++t) {
      const int p = target_.parents[t], s = source_of_[t];
      tq[t] = s >= 0 ? (sq[s] * align_[t]).normalized() : (p >= 0 ? tq[p] : Quat::Identity());
      lq[t] = p >= 0 ? (tq[p].conjugate() * tq[t]).normalized() : tq[t];
      lp[t] = target_.offsets[t];
    }
    // Root: put the target's hip joints (between its upper legs) where the source's are, scaled about the
    // origin: the floor stays at y = 0 and each leg has, in its own length, the reach the source's had.
    lp[0] = Vec3::Zero();
    forward_kinematics(target_, lp, lq, tp.data(), tq.data());
    lp[0] = scale_ * 0.5f * (sp[sr.left_upper_leg] + sp[sr.right_upper_leg]) - 0.5f * (tp[r.left_upper_leg] + tp[r.right_upper_leg]);
    if (!foot_ik_) continue;
    forward_kinematics(target_, lp, lq, tp.data(), tq.data());
    const Vec3 forward = (tq[r.hips] * Vec3::UnitX()).cross(Vec3::UnitY());
    // The ankles where the source's are, scaled. (Feet of other proportions cannot also keep the toes where
    // the source's are while the heel lifts: the ankle is what the features see.)
    leg_ik(target_, r.left_upper_leg, r.left_knee, r.left_foot, scale_ * sp[sr.left_foot], forward, tp, tq, lq);
    leg_ik(target_, r.right_upper_leg, r.right_knee, r.right_foot, scale_ * sp[sr.right_foot], forward, tp, tq, lq);
  }
  return out;
}

}  // namespace mmrl
