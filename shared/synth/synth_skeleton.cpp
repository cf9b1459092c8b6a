#include "shared/synth/synth_skeleton.h"

#include "shared/synth/synthesizer.h"

namespace mmrl {

using namespace synth;

Skeleton synth_skeleton() {
  Skeleton s;
  auto add = [&](const char* name, int parent, float x, float y, float z) {
    s.names.push_back(name);
    s.parents.push_back(parent);
    s.offsets.push_back(Vec3(x, y, z));
  };
  const float hx = static_cast<float>(kHipHalfWidth), hd = static_cast<float>(kHipDrop);
  const float th = static_cast<float>(kThigh), sh = static_cast<float>(kShin);
  const float td = static_cast<float>(kToeDrop), tf = static_cast<float>(kToeForward);
  add("Hips", -1, 0.0f, static_cast<float>(kHipsRestHeight), 0.0f);
  add("Spine", kHips, 0.0f, 0.10f, 0.0f);
  add("Spine1", kSpine, 0.0f, 0.11f, 0.0f);
  add("Spine2", kSpine1, 0.0f, 0.11f, 0.0f);
  add("Neck", kSpine2, 0.0f, 0.16f, 0.0f);
  add("Head", kNeck, 0.0f, 0.09f, 0.01f);
  for (int side = 0; side < 2; ++side) {  // left (+X) then right (-X): mirrored offsets
    const float m = side == 0 ? 1.0f : -1.0f;
    const int base = side == 0 ? kLeftShoulder : kRightShoulder;
    add(side == 0 ? "LeftShoulder" : "RightShoulder", kSpine2, m * 0.04f, 0.12f, 0.0f);
    add(side == 0 ? "LeftArm" : "RightArm", base, m * 0.14f, 0.0f, 0.0f);
    add(side == 0 ? "LeftForeArm" : "RightForeArm", base + 1, m * 0.28f, 0.0f, 0.0f);
    add(side == 0 ? "LeftHand" : "RightHand", base + 2, m * 0.26f, 0.0f, 0.0f);
  }
  for (int side = 0; side < 2; ++side) {
    const float m = side == 0 ? 1.0f : -1.0f;
    const int base = side == 0 ? kLeftUpLeg : kRightUpLeg;
    add(side == 0 ? "LeftUpLeg" : "RightUpLeg", kHips, m * hx, -hd, 0.0f);
    add(side == 0 ? "LeftLeg" : "RightLeg", base, 0.0f, -th, 0.0f);
    add(side == 0 ? "LeftFoot" : "RightFoot", base + 1, 0.0f, -sh, 0.0f);
    add(side == 0 ? "LeftToeBase" : "RightToeBase", base + 2, 0.0f, -td, tf);
  }
  return s;
}

}  // namespace mmrl
