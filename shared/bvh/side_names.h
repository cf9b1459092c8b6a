#pragma once
// Left/right markers in joint names, shared by the role finder and the mirror map.
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"

namespace mmrl {

enum class Side { None, Left, Right };

struct SideReading {
  Side side = Side::None;
  std::string base;  // lower-case letters and digits of the name without the marker ("LeftUpLeg" -> "upleg")
};

// Every plausible reading of a name ("LeftLeg" -> {Left,"leg"}, {Left,"eftleg"}, {None,"leftleg"});
// callers keep the reading whose base they recognise.
std::vector<SideReading> side_readings(const std::string& name);

// Names obtained by swapping a left/right marker (case kept), most specific rule first.
std::vector<std::string> mirrored_names(const std::string& name);

}  // namespace mmrl
