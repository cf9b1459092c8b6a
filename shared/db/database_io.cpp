// The database file: "MMRLDB" | u32 version | u64 payload size | payload | u64 FNV-1a 64 of the payload,
// then (version 2) u64 annex size | annex | u64 FNV-1a 64 of the annex (database_annex.h).
// All little-endian with explicit sizes. The payload's hash is also the database id.
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "shared/db/binary_io.h"
#include "shared/db/database_annex.h"
#include "shared/db/database_check.h"
#include "shared/db/database_payload.h"
#include "shared/io/atomic_file.h"

namespace mmrl {

namespace {

constexpr char kMagic[6] = {'M', 'M', 'R', 'L', 'D', 'B'};
constexpr size_t kHeaderBytes = 6 + 4 + 8, kTrailerBytes = 8;

void put(binary::Writer& w, const Vec3& v) { w.f32(v.x()), w.f32(v.y()), w.f32(v.z()); }
void put(binary::Writer& w, const Quat& q) { w.f32(q.w()), w.f32(q.x()), w.f32(q.y()), w.f32(q.z()); }
Vec3 get_vec3(binary::Reader& r, const char* f) {
  float x = r.f32(f), y = r.f32(f), z = r.f32(f);
  return Vec3(x, y, z);
}
Quat get_quat(binary::Reader& r, const char* f) {
  float w = r.f32(f), x = r.f32(f), y = r.f32(f), z = r.f32(f);
  return Quat(w, x, y, z);
}

int role_count() { return 11; }
int* role_ptr(RoleMap& r, int i) {
  int* p[] = {&r.hips, &r.spine, &r.head, &r.left_upper_leg, &r.left_knee, &r.left_foot, &r.left_toe,
              &r.right_upper_leg, &r.right_knee, &r.right_foot, &r.right_toe};
  return p[i];
}

[[noreturn]] void bad(const std::string& msg) { throw std::runtime_error("database file: " + msg); }

// Reads a count and checks that `count * bytes_each` bytes can still follow (guards corrupt sizes).
size_t checked_count(binary::Reader& r, uint64_t count, size_t bytes_each, const char* field) {
  if (bytes_each && count > r.remaining() / bytes_each)
    bad(std::string("truncated or inconsistent sizes: ") + field + " announce " + std::to_string(count) + " x " +
        std::to_string(bytes_each) + " bytes, only " + std::to_string(r.remaining()) + " left");
  return static_cast<size_t>(count);
}

}  // namespace

std::vector<uint8_t> database_payload(const Database& db) {
  binary::Writer w;
  const int J = db.joints(), F = db.frames;
  w.f32(db.fps);
  w.u32(static_cast<uint32_t>(J));
  for (int j = 0; j < J; ++j) {
    w.str(db.skeleton.names[j]);
    w.i32(db.skeleton.parents[j]);
    put(w, db.skeleton.offsets[j]);
  }
  RoleMap roles = db.roles;
  for (int i = 0; i < role_count(); ++i) w.i32(*role_ptr(roles, i));
  w.u32(static_cast<uint32_t>(F));
  w.u32(static_cast<uint32_t>(db.clip_names.size()));
  for (size_t c = 0; c < db.clip_names.size(); ++c) {
    w.str(db.clip_names[c]);
    w.i32(db.range_starts[c]);
    w.i32(db.range_stops[c]);
  }
  w.bytes.reserve(w.bytes.size() + static_cast<size_t>(F) * (J * 16 + 4 * 12 + 2 * 16 + 2 + 27 * 4 + 1) + 1024);
  for (const Quat& q : db.rotations) put(w, q);
  for (const Vec3& v : db.hip_positions) put(w, v);
  for (const Vec3& v : db.root_positions) put(w, v);
  for (const Quat& q : db.root_rotations) put(w, q);
  for (const Vec3& v : db.root_velocities) put(w, v);
  for (const Vec3& v : db.root_angular_velocities) put(w, v);
  for (const auto& c : db.contacts) w.u8(c[0]), w.u8(c[1]);
  w.u32(static_cast<uint32_t>(feature::kDims));
  for (float v : db.features) w.f32(v);
  for (float v : db.feature_mean) w.f32(v);
  for (float v : db.feature_scale) w.f32(v);
  for (float v : db.block_weights) w.f32(v);
  for (float v : db.feature_min) w.f32(v);
  for (float v : db.feature_max) w.f32(v);
  for (uint8_t s : db.searchable) w.u8(s);
  return std::move(w.bytes);
}

uint64_t database_content_hash(const Database& db) {
  std::vector<uint8_t> p = database_payload(db);
  return binary::fnv1a64(p.data(), p.size());
}

Database parse_database_payload(const uint8_t* bytes, size_t size) {
  binary::Reader r(bytes, size, "database file");
  Database db;
  db.fps = r.f32("fps");
  if (!(db.fps > 0.0f && db.fps < 10000.0f)) bad("fps " + std::to_string(db.fps) + " is not plausible");
  const size_t J = checked_count(r, r.u32("joint count"), 4 + 4 + 12, "skeleton");
  if (J < 2) bad("a database skeleton needs the root and at least one joint, found " + std::to_string(J));
  for (size_t j = 0; j < J; ++j) {
    db.skeleton.names.push_back(r.str("joint name"));
    int p = r.i32("joint parent");
    if (j == 0 ? p != -1 : (p < 0 || p >= static_cast<int>(j)))
      bad("joint " + std::to_string(j) + " has parent " + std::to_string(p));
    db.skeleton.parents.push_back(p);
    db.skeleton.offsets.push_back(get_vec3(r, "joint offset"));
  }
  for (int i = 0; i < role_count(); ++i) {
    int v = r.i32("roles");
    if (v < -1 || v >= static_cast<int>(J)) bad("role index " + std::to_string(v) + " out of range");
    *role_ptr(db.roles, i) = v;
  }
  if (db.roles.hips < 0 || db.roles.left_foot < 0 || db.roles.right_foot < 0)
    bad("roles hips/left_foot/right_foot are missing");
  const size_t F = r.u32("frame count");
  if (F > static_cast<size_t>(INT32_MAX)) bad("frame count too large");
  db.frames = static_cast<int>(F);
  const size_t C = checked_count(r, r.u32("clip count"), 4 + 4 + 4, "clips");
  int expect = 0;
  for (size_t c = 0; c < C; ++c) {
    db.clip_names.push_back(r.str("clip name"));
    int a = r.i32("clip start"), b = r.i32("clip stop");
    if (a != expect || b <= a || b > db.frames)
      bad("clip '" + db.clip_names.back() + "' range [" + std::to_string(a) + ", " + std::to_string(b) +
          ") is inconsistent (expected to start at " + std::to_string(expect) + ", end by " +
          std::to_string(db.frames) + ")");
    db.range_starts.push_back(a);
    db.range_stops.push_back(b);
    expect = b;
  }
  if (expect != db.frames)
    bad("clips cover " + std::to_string(expect) + " frames but the header says " + std::to_string(F));

  // Per-frame bytes: rotations, hip/root positions, root rotations, velocities, contacts, features, searchable.
  const size_t per_frame = J * 16 + 12 + 12 + 16 + 12 + 12 + 2 + feature::kDims * 4 + 1;
  checked_count(r, F, per_frame, "frame arrays");
  db.rotations.resize(F * J);
  for (auto& q : db.rotations) q = get_quat(r, "rotations");
  db.hip_positions.resize(F);
  for (auto& v : db.hip_positions) v = get_vec3(r, "hip positions");
  db.root_positions.resize(F);
  for (auto& v : db.root_positions) v = get_vec3(r, "root positions");
  db.root_rotations.resize(F);
  for (auto& q : db.root_rotations) q = get_quat(r, "root rotations");
  db.root_velocities.resize(F);
  for (auto& v : db.root_velocities) v = get_vec3(r, "root velocities");
  db.root_angular_velocities.resize(F);
  for (auto& v : db.root_angular_velocities) v = get_vec3(r, "root angular velocities");
  db.contacts.resize(F);
  for (auto& c : db.contacts) {
    c[0] = r.u8("contacts"), c[1] = r.u8("contacts");
    if (c[0] > 1 || c[1] > 1) bad("contact labels must be 0 or 1");
  }
  const uint32_t D = r.u32("feature dimension");
  if (D != static_cast<uint32_t>(feature::kDims))
    bad("feature dimension " + std::to_string(D) + ", this build expects " + std::to_string(feature::kDims));
  db.features.resize(F * D);
  for (auto& v : db.features) v = r.f32("features");
  for (auto& v : db.feature_mean) v = r.f32("feature mean");
  for (auto& v : db.feature_scale) {
    v = r.f32("feature scale");
    if (!(v > 0.0f)) bad("feature scales must be positive");
  }
  for (auto& v : db.block_weights) v = r.f32("block weights");
  db.feature_min.resize(D);
  for (auto& v : db.feature_min) v = r.f32("feature min");
  db.feature_max.resize(D);
  for (auto& v : db.feature_max) v = r.f32("feature max");
  db.searchable.resize(F);
  for (auto& s : db.searchable) {
    s = r.u8("searchable");
    if (s > 1) bad("searchable flags must be 0 or 1");
  }
  if (r.remaining() != 0) bad(std::to_string(r.remaining()) + " unexpected bytes after the payload's fields");
  try {
    check_database_values(db);
  } catch (const std::runtime_error& e) {
    bad(e.what());
  }
  return db;
}

std::vector<uint8_t> serialize_database(const Database& db) {
  if (static_cast<size_t>(db.frames) * db.joints() != db.rotations.size() ||
      db.features.size() != static_cast<size_t>(db.frames) * feature::kDims ||
      db.searchable.size() != static_cast<size_t>(db.frames) || db.contacts.size() != db.searchable.size() ||
      db.hip_positions.size() != db.searchable.size() || db.root_positions.size() != db.searchable.size() ||
      db.root_rotations.size() != db.searchable.size() || db.root_velocities.size() != db.searchable.size() ||
      db.root_angular_velocities.size() != db.searchable.size() ||
      db.feature_min.size() != static_cast<size_t>(feature::kDims) ||
      db.feature_max.size() != static_cast<size_t>(feature::kDims) ||
      db.range_starts.size() != db.clip_names.size() || db.range_stops.size() != db.clip_names.size())
    throw std::runtime_error("serialize_database: the database's arrays are inconsistent with its frame count");
  std::vector<uint8_t> payload = database_payload(db);
  if (!db.provenance.empty() && db.provenance.size() != db.clip_names.size())
    throw std::runtime_error("serialize_database: provenance does not match the clips");
  std::vector<uint8_t> annex = database_annex(db);
  binary::Writer w;
  w.bytes.reserve(kHeaderBytes + payload.size() + kTrailerBytes + 8 + annex.size() + 8);
  w.raw(reinterpret_cast<const uint8_t*>(kMagic), 6);
  w.u32(kDatabaseFormatVersion);
  w.u64(payload.size());
  w.raw(payload.data(), payload.size());
  w.u64(binary::fnv1a64(payload.data(), payload.size()));
  w.u64(annex.size());
  w.raw(annex.data(), annex.size());
  w.u64(binary::fnv1a64(annex.data(), annex.size()));
  return std::move(w.bytes);
}

Database deserialize_database(const uint8_t* bytes, size_t size) {
  if (bytes == nullptr || size < 6 || std::memcmp(bytes, kMagic, 6) != 0)
    bad("bad magic (not an mmrl database: expected \"MMRLDB\")");
  binary::Reader h(bytes, size, "database file");
  h.pos = 6;
  const uint32_t version = h.u32("format version");
  if (version != kDatabaseFormatVersion && version != 1)
    bad("format version " + std::to_string(version) + " is not supported (this build reads versions 1 and " +
        std::to_string(kDatabaseFormatVersion) + "); rebuild the database");
  const uint64_t n = h.u64("payload size");
  if (n > h.remaining() || h.remaining() - n < kTrailerBytes)
    bad("truncated: the header announces a " + std::to_string(n) + "-byte payload plus checksum, but only " +
        std::to_string(h.remaining()) + " bytes follow");
  if (version == 1 && h.remaining() - n > kTrailerBytes)
    bad(std::to_string(h.remaining() - n - kTrailerBytes) + " unexpected bytes after the checksum");
  const uint8_t* payload = bytes + kHeaderBytes;
  h.pos += n;
  const uint64_t stored = h.u64("checksum");
  const uint64_t actual = binary::fnv1a64(payload, n);
  if (stored != actual) bad("checksum mismatch (the file is corrupted)");
  const uint8_t* annex = nullptr;
  uint64_t annex_size = 0;
  if (version >= 2) {
    annex_size = h.u64("annex size");
    if (annex_size > h.remaining() || h.remaining() - annex_size < kTrailerBytes)
      bad("truncated: the annex announces " + std::to_string(annex_size) + " bytes plus checksum, only " +
          std::to_string(h.remaining()) + " bytes follow");
    if (h.remaining() - annex_size > kTrailerBytes)
      bad(std::to_string(h.remaining() - annex_size - kTrailerBytes) + " unexpected bytes after the annex checksum");
    annex = bytes + h.pos;
    h.pos += annex_size;
    if (h.u64("annex checksum") != binary::fnv1a64(annex, annex_size)) bad("annex checksum mismatch (the file is corrupted)");
  }
  Database db = parse_database_payload(payload, n);
  if (annex) parse_database_annex(annex, annex_size, db);
  db.id = actual;
  return db;
}

void save_database(const std::string& path, const Database& db) {
  const std::vector<uint8_t> bytes = serialize_database(db);
  io::write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Database load_database(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("load_database: cannot open '" + path + "'");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return deserialize_database(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace mmrl
