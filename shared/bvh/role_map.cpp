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
  };
  return specs;
}

int find_by_name(const Skeleton& skeleton, const RoleSpec& spec) {
  std::vector<std::vector<SideReading>> readings(skeleton.size());
  for (int j = 0; j < skeleton.size(); ++j) readings[j] = side_readings(skeleton.names[j]);
  for (const char* base : spec.bases)
    for (int j = 0; j < skeleton.size(); ++j)
      for (const SideReading& r : readings[j])
        if (r.side == spec.side && r.base == base) return j;
  return -1;
}

}  // namespace

std::vector<std::string> role_names() {
  std::vector<std::string> out;
  for (const RoleSpec& s : role_specs()) out.push_back(s.key);
  return out;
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

}  // namespace mmrl
