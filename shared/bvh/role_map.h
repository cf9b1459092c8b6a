#pragma once
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"

namespace mmrl {

// The joints the features, the root, retargeting and a character's body need, found by name for common
// rigs (CMU/cgspeed MotionBuilder, CMU 3dsMax, the 19-joint cmu16 rig, LaFAN1, 100STYLE, Mixamo, the
// synthesizer's). The first eleven are what the features need; the upper-body ones are optional.
struct RoleMap {
  int hips = -1, spine = -1, head = -1;
  int left_upper_leg = -1, left_knee = -1, left_foot = -1, left_toe = -1;
  int right_upper_leg = -1, right_knee = -1, right_foot = -1, right_toe = -1;
  // Optional: found by name, checked against the hierarchy (each one an ancestor of the next).
  int chest = -1;  // where the neck and the arms branch off (may equal spine)
  int neck = -1;
  int left_shoulder = -1, left_arm = -1, left_forearm = -1, left_hand = -1;     // clavicle, upper arm, ...
  int right_shoulder = -1, right_arm = -1, right_forearm = -1, right_hand = -1;

  bool complete() const;          // every required role found (toes optional -> foot used)
  std::string missing() const;    // comma-separated names of missing roles
};

// Finds roles by name patterns; throws std::runtime_error listing the missing roles.
RoleMap find_roles(const Skeleton& skeleton);
// Same, but roles named in the JSON object {"hips": "pelvis", "left_foot": "lfoot", ...} override.
RoleMap find_roles(const Skeleton& skeleton, const std::string& override_json);
// Non-throwing variant for callers that can live with missing roles (check complete()/missing());
// a malformed override or an unknown role / joint name still throws.
RoleMap match_roles(const Skeleton& skeleton, const std::string& override_json = std::string());
// JSON keys of the roles, in RoleMap order: hips, spine, head, left_upper_leg, ..., right_toe, chest, neck, ...
std::vector<std::string> role_names();
// The same roles as pointers to members, in role_names() order (for code that walks every role).
const std::vector<int RoleMap::*>& role_fields();
// Number of roles the features need (the first entries of role_names()).
constexpr int kFeatureRoleCount = 11;

// The same map on a skeleton whose joints were renumbered: index_map[old] = new (or -1).
RoleMap remap_roles(const RoleMap& roles, const std::vector<int>& index_map);

}  // namespace mmrl
