// libFuzzer target: the role-map override reader (`db build --roles JSON`), on a biped skeleton.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "bvh/biped.h"
#include "shared/bvh/flat_json.h"
#include "shared/bvh/role_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const mmrl::Skeleton skeleton = mmrl::test::biped();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mmrl::parse_flat_json_object(text);
    mmrl::find_roles(skeleton, text);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
