#include "shared/bvh/bvh_import.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shared/anim/kinematics.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_pose.h"
#include "shared/bvh/frame_cleanup.h"
#include "shared/bvh/ground.h"
#include "shared/bvh/motion_repair.h"
#include "shared/bvh/resample.h"
#include "shared/bvh/units_axes.h"

namespace mmrl {

namespace {

// 1/0.0083333 is 120.0005: snap rates that are meant to be whole numbers.
double snapped_fps(double frame_time) {
  double fps = 1.0 / frame_time;
  double r = std::round(fps);
  return std::abs(fps - r) < 1e-3 * fps ? r : fps;
}

bool has_scale_channels(const BvhDocument& doc) {
  for (const BvhJoint& j : doc.joints)
    for (BvhChannel c : j.channels)
      if (c == BvhChannel::Xscale || c == BvhChannel::Yscale || c == BvhChannel::Zscale) return true;
  return false;
}

// End Sites that end a foot with no toe joint (doc.joints indices): kept as joints, they give the toe role.
std::vector<int> foot_end_sites(const BvhDocument& doc, const std::vector<int>& doc_index, const RoleMap& roles) {
  std::vector<int> out;
  for (auto [foot, toe] : {std::pair{roles.left_foot, roles.left_toe}, {roles.right_foot, roles.right_toe}}) {
    if (foot < 0 || toe != foot) continue;
    const int d = doc_index[foot];
    int tip = -1, children = 0;
    for (size_t k = 0; k < doc.joints.size(); ++k)
      if (doc.joints[k].parent == d) {
        ++children;
        if (doc.joints[k].end_site && doc.joints[k].offset.norm() > 1e-9) tip = static_cast<int>(k);
      }
    if (tip >= 0 && children == 1) out.push_back(tip);
  }
  return out;
}

Clip cut(const Clip& c, int joints, int first, int last) {
  Clip out;
  out.name = c.name;
  out.fps = c.fps;
  out.frames = last - first + 1;
  const size_t J = static_cast<size_t>(joints);
  out.positions.assign(c.positions.begin() + first * J, c.positions.begin() + (last + 1) * J);
  out.rotations.assign(c.rotations.begin() + first * J, c.rotations.begin() + (last + 1) * J);
  return out;
}

}  // namespace

ImportedClip import_bvh(const BvhDocument& doc, const std::string& name, const ImportOptions& options) {
  validate_bvh(doc, name);
  if (options.scale < 0.0 || !std::isfinite(options.scale))
    throw std::invalid_argument(name + ": import scale must be positive (or 0 to infer)");
  if (!(options.target_fps == 0.0 || (options.target_fps >= 1.0 && options.target_fps <= 1.0 / kMinFrameTime)))
    throw std::invalid_argument(name + ": target fps must be in 1..10000 (or 0 to keep the file's rate)");
  if (!(options.scale <= 1e6))
    throw std::invalid_argument(name + ": import scale must be at most 1e6 (file units -> metres)");

  ImportedClip out;
  ImportReport& rep = out.report;
  rep.frames_in = doc.frames;

  std::vector<int> doc_index;
  Skeleton skel = bvh_skeleton(doc, &doc_index);
  RoleMap roles = match_roles(skel, options.role_map_json);
  if (std::vector<int> tips = foot_end_sites(doc, doc_index, roles); !tips.empty()) {
    skel = bvh_skeleton(doc, &doc_index, tips);
    roles = match_roles(skel, options.role_map_json);
    for (auto [foot, toe] : {std::pair{&RoleMap::left_foot, &RoleMap::left_toe}, {&RoleMap::right_foot, &RoleMap::right_toe}}) {
      if (roles.*foot < 0 || roles.*toe != roles.*foot) continue;
      for (int j = 0; j < skel.size(); ++j)
        if (skel.parents[j] == roles.*foot && doc.joints[doc_index[j]].end_site) {
          roles.*toe = j;
          rep.repairs.push_back("'" + skel.names[roles.*foot] + "' has no toe joint: its End Site is the toe contact point");
        }
    }
  }
  const int J = skel.size();
  Clip raw = bvh_clip(doc, skel, doc_index);
  raw.name = name;
  raw.fps = static_cast<float>(snapped_fps(doc.frame_time));
  if (has_scale_channels(doc)) rep.warnings.push_back("scale channels are ignored");

  FrameCleanup fc = find_clean_frames(doc, skel, raw, options.remove_reference_pose, options.remove_broken_frames);
  if (fc.last < fc.first) throw BvhError(name + ": no usable frames after removing broken ones");
  rep.dropped_reference = fc.dropped_reference;
  rep.dropped_broken = fc.dropped_broken;
  if (fc.dropped_reference) rep.repairs.push_back("frame 0: reference pose (T-pose) removed");
  if (fc.dropped_broken)
    rep.repairs.push_back(std::to_string(fc.dropped_broken) + " all-zero or frozen frame(s) cut from the ends (kept " +
                          std::to_string(fc.first) + "-" + std::to_string(fc.last) + ")");
  repair_frames(raw, J, fc.repaired);
  if (!fc.repaired.empty())
    rep.repairs.push_back(std::to_string(fc.repaired.size()) + " all-zero frame(s) inside the clip interpolated");
  Clip clip = cut(raw, J, fc.first, fc.last);

  const bool need_roles = options.scale == 0.0 || options.up == UpAxis::Auto;
  if (!roles.complete()) {
    if (need_roles)
      throw BvhError(name + ": cannot infer units/up axis: no joint found for role(s) " + roles.missing() +
                     " (pass a role map override, or scale and up axis)");
    rep.warnings.push_back("no joint found for role(s) " + roles.missing());
  }

  // Units.
  if (options.scale > 0.0) {
    rep.scale = options.scale;
  } else {
    double leg = leg_length(skel, roles);
    if (!(leg > 0.0)) throw BvhError(name + ": cannot infer units: the leg chain has no length");
    UnitGuess g = infer_unit(leg);
    rep.scale = g.scale;
    if (g.leg_metres < 0.5 || g.leg_metres > 1.4) {
      std::ostringstream w;
      w << "leg length " << g.leg_metres << " m in " << g.unit << " is unusual; pass a scale if wrong";
      rep.warnings.push_back(w.str());
    }
  }

  // Up axis.
  if (options.up == UpAxis::Auto) {
    bool sure = true;
    rep.up = infer_up_axis(skel, roles, &sure);
    if (!sure) rep.warnings.push_back("rest pose stands along neither +Y nor +Z; assumed Y up");
  } else {
    rep.up = options.up;
  }

  // File units/axes -> metres, Y up: scale every translation, change basis of every transform.
  const Quat C = rep.up == UpAxis::Z ? z_up_to_y_up() : Quat::Identity();
  const Quat Ci = C.conjugate();
  const float s = static_cast<float>(rep.scale);
  for (Vec3& o : skel.offsets) o = s * (C * o);
  for (Vec3& p : clip.positions) p = s * (C * p);
  for (Quat& q : clip.rotations) q = (C * q * Ci).normalized();

  if (options.repair_motion) {
    RepairLog rl = repair_implausible_motion(skel, clip, fc.first);
    rep.root_jumps = rl.root_jumps;
    rep.frames_interpolated = rl.frames_interpolated;
    rep.frames_cut = rl.frames_cut;
    rep.repairs.insert(rep.repairs.end(), rl.notes.begin(), rl.notes.end());
  }
  if (options.ground && roles.left_foot >= 0 && roles.right_foot >= 0) {
    const float floor = estimate_ground(skel, roles, clip);
    if (std::abs(floor) > options.ground_tolerance) {
      rep.ground_shift = -floor;
      for (int f = 0; f < clip.frames; ++f) clip.positions[static_cast<size_t>(f) * J].y() -= floor;
      std::ostringstream n;
      n.precision(3);
      n << "feet stood " << floor << " m " << (floor > 0 ? "above" : "below") << " the floor: clip moved onto y = 0";
      rep.repairs.push_back(n.str());
    }
  }
  const MotionSpeeds peak = peak_speeds(skel, clip);
  const PlausibleMotion limits;
  if (peak.root > limits.root_speed || peak.joint > limits.joint_speed) {
    std::ostringstream w;
    w.precision(3);
    w << "still faster than a person: root " << peak.root << " m/s, joints " << peak.joint << " m/s relative to it";
    rep.warnings.push_back(w.str());
  }

  if (options.target_fps > 0.0 && std::abs(clip.fps - options.target_fps) > 1e-6 * options.target_fps)
    clip = resample_clip(clip, J, options.target_fps);
  clip.name = name;

  rep.frames_out = clip.frames;
  out.skeleton = std::move(skel);
  out.roles = roles;
  out.clip = std::move(clip);
  return out;
}

ImportedClip import_bvh_file(const std::string& path, const ImportOptions& options) {
  BvhDocument doc = load_bvh_file(path);
  std::string name = path;
  size_t slash = name.find_last_of("/\\");
  if (slash != std::string::npos) name = name.substr(slash + 1);
  size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return import_bvh(doc, name, options);
}

}  // namespace mmrl
