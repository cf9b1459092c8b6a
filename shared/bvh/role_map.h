#pragma once
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"

namespace mmrl {

// The joints the features and root need, found by name for common rigs
// (CMU/cgspeed MotionBuilder, CMU 3dsMax, the 19-joint cmu16 rig, LaFAN1, 100STYLE, the synthesizer's).
struct RoleMap {
  int hips = -1, spine = -1, head = -1;
  int left_upper_leg = -1, left_knee = -1, left_foot = -1, left_toe = -1;
  int right_upper_leg = -1, right_knee = -1, right_foot = -1, right_toe = -1;

  bool complete() const;          // every role found (toes optional -> foot used)
  std::string missing() const;    // comma-separated names of missing roles
};

// Finds roles by name patterns; throws std::runtime_error listing the missing roles.
RoleMap find_roles(const Skeleton& skeleton);
// Same, but roles named in the JSON object {"hips": "pelvis", "left_foot": "lfoot", ...} override.
RoleMap find_roles(const Skeleton& skeleton, const std::string& override_json);
// Non-throwing variant for callers that can live with missing roles (check complete()/missing());
// a malformed override or an unknown role / joint name still throws.
RoleMap match_roles(const Skeleton& skeleton, const std::string& override_json = std::string());
// JSON keys of the roles, in RoleMap order: hips, spine, head, left_upper_leg, ..., right_toe.
std::vector<std::string> role_names();

}  // namespace mmrl
