#include "shared/db/database_annex.h"

#include <stdexcept>
#include <string>

#include "shared/db/binary_io.h"

namespace mmrl {

namespace {

constexpr uint32_t kAnnexVersion = 1;
constexpr uint32_t kMaxNotes = 1u << 16;

[[noreturn]] void bad(const std::string& msg) { throw std::runtime_error("database file annex: " + msg); }

}  // namespace

std::vector<uint8_t> database_annex(const Database& db) {
  binary::Writer w;
  w.u32(kAnnexVersion);
  const std::vector<std::string> names = role_names();
  const auto& fields = role_fields();
  uint32_t extra = 0;
  for (size_t i = kFeatureRoleCount; i < fields.size(); ++i) extra += db.roles.*fields[i] >= 0;
  w.u32(extra);
  for (size_t i = kFeatureRoleCount; i < fields.size(); ++i)
    if (db.roles.*fields[i] >= 0) {
      w.str(names[i]);
      w.i32(db.roles.*fields[i]);
    }
  w.u32(static_cast<uint32_t>(db.provenance.size()));
  for (const ClipProvenance& p : db.provenance) {
    w.str(p.source);
    w.u32(static_cast<uint32_t>(p.notes.size()));
    for (const std::string& n : p.notes) w.str(n);
  }
  return std::move(w.bytes);
}

void parse_database_annex(const uint8_t* bytes, size_t size, Database& db) {
  binary::Reader r(bytes, size, "database file annex");
  const uint32_t version = r.u32("annex version");
  if (version != kAnnexVersion) bad("version " + std::to_string(version) + " is not supported");
  const std::vector<std::string> names = role_names();
  const auto& fields = role_fields();
  const uint32_t roles = r.u32("role count");
  if (roles > fields.size()) bad("announces " + std::to_string(roles) + " roles");
  for (uint32_t k = 0; k < roles; ++k) {
    const std::string key = r.str("role name");
    const int index = r.i32("role index");
    size_t i = kFeatureRoleCount;
    while (i < fields.size() && names[i] != key) ++i;
    if (i == fields.size()) bad("unknown role '" + key + "'");
    if (index < 0 || index >= db.joints()) bad("role '" + key + "' index " + std::to_string(index) + " out of range");
    db.roles.*fields[i] = index;
  }
  const uint32_t clips = r.u32("provenance count");
  if (clips != 0 && clips != db.clip_names.size())
    bad("provenance for " + std::to_string(clips) + " clips, the database has " + std::to_string(db.clip_names.size()));
  db.provenance.resize(clips);
  for (ClipProvenance& p : db.provenance) {
    p.source = r.str("clip source");
    const uint32_t n = r.u32("note count");
    if (n > kMaxNotes || n > r.remaining() / 4) bad("note count " + std::to_string(n) + " is not plausible");
    for (uint32_t k = 0; k < n; ++k) p.notes.push_back(r.str("clip note"));
  }
  if (r.remaining() != 0) bad(std::to_string(r.remaining()) + " unexpected bytes at its end");
}

}  // namespace mmrl
