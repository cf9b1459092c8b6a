#include "shared/bvh/role_map.h"

#include <stdexcept>

#include "shared/bvh/flat_json.h"
#include "shared/bvh/side_names.h"

namespace mmrl {

namespace {

struct RoleSpec {
  const char* key;          // JSON key
  int RoleMap::*field;
  Side side;
  bool optional;
  std::vector<const char*> bases;  // recognised base names, preferred first
};

const std::vector<RoleSpec>& role_specs() {
  static const std::vector<const char*> upper = {"upleg", "upperleg", "thigh", "femur", "hip", "uleg"};
  static const std::vector<const char*> knee = {"leg", "knee", "calf", "tibia", "shin", "lowerleg", "loleg", "lleg"};
  static const std::vector<const char*> foot = {"foot", "ankle"};
  static const std::vector<const char*> toe = {"toebase", "toe", "toes", "toe0", "ball", "toe1"};
  static const std::vector<const char*> clavicle = {"clavicle", "collar", "clav", "shoulder"};
  static const std::vector<const char*> arm = {"arm", "upperarm", "humerus", "uparm", "shoulder"};
  static const std::vector<const char*> forearm = {"forearm", "lowerarm", "radius", "elbow", "loarm", "lowarm"};
  static const std::vector<const char*> hand = {"hand", "wrist"};
  static const std::vector<RoleSpec> specs = {
      {"hips", &RoleMap::hips, Side::None, false, {"hips", "pelvis", "hip"}},
      {"spine", &RoleMap::spine, Side::None, false,
       {"spine", "spine1", "chest", "thorax", "spine2", "lowerback", "spine0", "torso", "abdomen"}},
      {"head", &RoleMap::head, Side::None, false, {"head"}},
      {"left_upper_leg", &RoleMap::left_upper_leg, Side::Left, false, upper},
      {"left_knee", &RoleMap::left_knee, Side::Left, false, knee},
      {"left_foot", &RoleMap::left_foot, Side::Left, false, foot},
      {"left_toe", &RoleMap::left_toe, Side::Left, true, toe},
      {"right_upper_leg", &RoleMap::right_upper_leg, Side::Right, false, upper},
      {"right_knee", &RoleMap::right_knee, Side::Right, false, knee},
      {"right_foot", &RoleMap::right_foot, Side::Right, false, foot},
      {"right_toe", &RoleMap::right_toe, Side::Right, true, toe},
      {"chest", &RoleMap::chest, Side::None, true, {}},  // found from the hierarchy (see below)
      {"neck", &RoleMap::neck, Side::None, true, {"neck", "neck1", "neck0"}},
      {"left_shoulder", &RoleMap::left_shoulder, Side::Left, true, clavicle},
      {"left_arm", &RoleMap::left_arm, Side::Left, true, arm},
      {"left_forearm", &RoleMap::left_forearm, Side::Left, true, forearm},
      {"left_hand", &RoleMap::left_hand, Side::Left, true, hand},
      {"right_shoulder", &RoleMap::right_shoulder, Side::Right, true, clavicle},
      {"right_arm", &RoleMap::right_arm, Side::Right, true, arm},
      {"right_forearm", &RoleMap::right_forearm, Side::Right, true, forearm},
      {"right_hand", &RoleMap::right_hand, Side::Right, true, hand},
  };
  return specs;
}

int find_by_name(const Skeleton& skeleton, const RoleSpec& spec, int exclude = -1) {
  std::vector<std::vector<SideReading>> readings(skeleton.size());
  for (int j = 0; j < skeleton.size(); ++j) readings[j] = side_readings(skeleton.names[j]);
  for (const char* base : spec.bases)
    for (int j = 0; j < skeleton.size(); ++j)
      for (const SideReading& r : readings[j])
        if (j != exclude && r.side == spec.side && r.base == base) return j;
  return -1;
}

const RoleSpec& spec_of(int RoleMap::*field) {
  for (const RoleSpec& s : role_specs())
    if (s.field == field) return s;
  throw std::logic_error("role_map: unknown role field");
}

// a is a strict ancestor of j.
bool is_ancestor(const Skeleton& s, int a, int j) {
  if (a < 0 || j < 0) return false;
  for (int p = s.parents[j]; p >= 0; p = s.parents[p])
    if (p == a) return true;
  return false;
}

int common_ancestor(const Skeleton& s, int a, int b) {
  if (a < 0) return b;
  if (b < 0) return a;
  for (int x = a; x >= 0; x = s.parents[x])
    if (x == b || is_ancestor(s, x, b)) return x;
  return -1;
}

// An arm found by name, checked against the hierarchy: the forearm must hold the hand, the upper arm the
// forearm, the clavicle the upper arm ("LeftShoulder" is a clavicle in MotionBuilder rigs and an upper arm
// in some others; the structure decides).
void resolve_arm(const Skeleton& s, int& shoulder, int& arm, int& forearm, int& hand, int RoleMap::*shoulder_field) {
  if (hand >= 0 && !is_ancestor(s, forearm, hand)) forearm = s.parents[hand];
  if (forearm >= 0 && !is_ancestor(s, arm, forearm)) arm = s.parents[forearm];
  if (arm >= 0 && (shoulder == arm || !is_ancestor(s, shoulder, arm))) {
    shoulder = find_by_name(s, spec_of(shoulder_field), arm);
    if (!is_ancestor(s, shoulder, arm)) shoulder = -1;
  }
}

// The joint the neck and both arms hang from; falls back to the neck's (or head's) parent, then the spine.
int find_chest(const Skeleton& s, const RoleMap& m) {
  const int top = m.neck >= 0 ? m.neck : m.head;
  int l = m.left_shoulder >= 0 ? m.left_shoulder : m.left_arm;
  int r = m.right_shoulder >= 0 ? m.right_shoulder : m.right_arm;
  int c = -1;
  if (top >= 0 && l >= 0 && r >= 0) c = common_ancestor(s, common_ancestor(s, top, l), r);
  else if (top >= 0) c = s.parents[top];
  if (c == m.spine || is_ancestor(s, m.spine, c)) return c;
  return m.spine;
}

}  // namespace

std::vector<std::string> role_names() {
  std::vector<std::string> out;
  for (const RoleSpec& s : role_specs()) out.push_back(s.key);
  return out;
}

const std::vector<int RoleMap::*>& role_fields() {
  static const std::vector<int RoleMap::*> fields = [] {
    std::vector<int RoleMap::*> f;
    for (const RoleSpec& s : role_specs()) f.push_back(s.field);
    return f;
  }();
  return fields;
}

bool RoleMap::complete() const { return missing().empty(); }

std::string RoleMap::missing() const {
  std::string out;
  for (const RoleSpec& s : role_specs())
    if (!s.optional && this->*s.field < 0) out += (out.empty() ? "" : ", ") + std::string(s.key);
  return out;
}

RoleMap match_roles(const Skeleton& skeleton, const std::string& override_json) {
  RoleMap m;
  for (const RoleSpec& s : role_specs()) m.*s.field = find_by_name(skeleton, s);
  if (m.neck >= 0 && !is_ancestor(skeleton, m.neck, m.head)) m.neck = -1;
  resolve_arm(skeleton, m.left_shoulder, m.left_arm, m.left_forearm, m.left_hand, &RoleMap::left_shoulder);
  resolve_arm(skeleton, m.right_shoulder, m.right_arm, m.right_forearm, m.right_hand, &RoleMap::right_shoulder);
  if (!override_json.empty()) {
    for (const auto& [key, joint] : parse_flat_json_object(override_json)) {
      const RoleSpec* spec = nullptr;
      for (const RoleSpec& s : role_specs())
        if (key == s.key) spec = &s;
      if (!spec) {
        std::string known;
        for (const RoleSpec& s : role_specs()) known += (known.empty() ? "" : ", ") + std::string(s.key);
        throw std::runtime_error("role map override: unknown role '" + key + "' (known roles: " + known + ")");
      }
      int j = skeleton.find(joint);
      if (j < 0)
        throw std::runtime_error("role map override: role '" + key + "' names joint '" + joint +
                                 "', which is not in the skeleton");
      m.*spec->field = j;
    }
  }
  if (m.chest < 0 && m.spine >= 0) m.chest = find_chest(skeleton, m);
  // Toes are optional: the foot stands in for them.
  if (m.left_toe < 0) m.left_toe = m.left_foot;
  if (m.right_toe < 0) m.right_toe = m.right_foot;
  return m;
}

RoleMap find_roles(const Skeleton& skeleton) { return find_roles(skeleton, std::string()); }

RoleMap find_roles(const Skeleton& skeleton, const std::string& override_json) {
  RoleMap m = match_roles(skeleton, override_json);
  if (!m.complete())
    throw std::runtime_error("no joint found by name for role(s): " + m.missing() +
                             " - pass a role map override such as {\"hips\": \"pelvis\", \"left_foot\": \"lfoot\"}");
  return m;
}

RoleMap remap_roles(const RoleMap& roles, const std::vector<int>& index_map) {
  RoleMap out;
  for (int RoleMap::*f : role_fields()) {
    const int j = roles.*f;
    out.*f = j >= 0 && j < static_cast<int>(index_map.size()) ? index_map[j] : -1;
  }
  return out;
}

}  // namespace mmrl
