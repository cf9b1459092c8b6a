// libFuzzer target: the database loader. The input is a payload that gets a valid header and checksum
// (so the fuzzer reaches the field and value checks instead of stopping at the checksum); a database the
// loader accepts must then be searchable without a crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "shared/db/binary_io.h"
#include "shared/db/database.h"
#include "shared/db/database_payload.h"
#include "shared/search/search.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mmrl::binary::Writer w;
  const char magic[6] = {'M', 'M', 'R', 'L', 'D', 'B'};
  w.raw(reinterpret_cast<const uint8_t*>(magic), 6);
  w.u32(mmrl::kDatabaseFormatVersion);
  w.u64(size);
  w.raw(data, size);
  w.u64(mmrl::binary::fnv1a64(data, size));
  try {
    const mmrl::Database db = mmrl::deserialize_database(w.bytes.data(), w.bytes.size());
    const mmrl::SearchIndex index(db);
    for (int f = 0; f < db.frames && f < 8; ++f) index.search(db.feature(f));
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  // The raw bytes as a whole file too (header and checksum handling).
  try {
    mmrl::deserialize_database(data, size);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
