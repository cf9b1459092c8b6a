// libFuzzer target: the BVH importer on any bytes, then the database built from what it imported.
// A refusal (BvhError, std::invalid_argument, std::runtime_error) is the expected outcome of bad input;
// a crash, a sanitizer report, another exception or a huge allocation is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/db/database.h"
#include "shared/db/database_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const mmrl::ImportedClip c = mmrl::import_bvh(mmrl::parse_bvh(text, "fuzz.bvh"), "fuzz");
    if (!c.roles.complete() || c.clip.frames > 4000) return 0;  // the builder needs the roles; keep runs short
    mmrl::Motion m;
    m.skeleton = c.skeleton;
    m.clips.push_back(c.clip);
    const mmrl::Database db = mmrl::build_database(m, c.roles);
    mmrl::check_database_usable(db);
    const std::vector<uint8_t> bytes = mmrl::serialize_database(db);
    mmrl::deserialize_database(bytes.data(), bytes.size());  // what db build writes, the loader reads
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
