// JS class Database: load from bytes, synthesize the default data, read the skeleton, roles and features.
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <emscripten/bind.h>

#include "shared/db/database.h"
#if __has_include("shared/db/database_sources.h")
#include "shared/db/database_sources.h"
#define MMRL_HAS_DATABASE_SOURCES 1
#endif
#include "wasm/handles.h"
#include "wasm/js_arrays.h"
#include "wasm/js_error.h"

namespace mmrl::wasm {
namespace {

DatabaseHandle from_bytes(const val& bytes) {
  return guard([&] {
    const std::vector<uint8_t> b = bytes_from_js(bytes);
    return DatabaseHandle{std::make_shared<const Database>(deserialize_database(b.data(), b.size()))};
  });
}

DatabaseHandle synthesize(double seed, double minutes, bool mirror) {
  return guard([&] {
    const uint64_t s = seed_from_js(seed);
    if (!(minutes > 0.0) || minutes > 120.0) throw std::invalid_argument("synthesize: minutes must be in (0, 120]");
#ifdef MMRL_HAS_DATABASE_SOURCES
    return DatabaseHandle{std::make_shared<const Database>(build_default_database(s, minutes, mirror))};
#else
    (void)s; (void)mirror;
    throw std::runtime_error("synthesize: this build has no default database sources");
    return DatabaseHandle{};
#endif
  });
}

const Database& get(const DatabaseHandle& h) {
  if (!h.db) throw std::runtime_error("database is empty");
  return *h.db;
}

int frames(const DatabaseHandle& h) { return guard([&] { return get(h).frames; }); }
int joints(const DatabaseHandle& h) { return guard([&] { return get(h).joints(); }); }
float fps(const DatabaseHandle& h) { return guard([&] { return get(h).fps; }); }

std::string id_hex(const DatabaseHandle& h) {
  return guard([&] {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(get(h).id));
    return std::string(buf);
  });
}

val joint_names(const DatabaseHandle& h) {
  return guard([&] {
    val out = val::array();
    for (const auto& n : get(h).skeleton.names) out.call<void>("push", n);
    return out;
  });
}

val joint_parents(const DatabaseHandle& h) {
  return guard([&] {
    const auto& p = get(h).skeleton.parents;
    std::vector<int32_t> v(p.begin(), p.end());
    return int32_copy(v.data(), v.size());
  });
}

// Rest offsets, joints x 3 (metres): with the names and parents, the skeleton a character's body is built on.
val joint_offsets(const DatabaseHandle& h) {
  return guard([&] {
    std::vector<float> v;
    for (const Vec3& o : get(h).skeleton.offsets) v.insert(v.end(), {o.x(), o.y(), o.z()});
    return float32_copy(v.data(), v.size());
  });
}

// The roles the database knows ({hips: 1, left_hand: 17, ...}; roles it lacks are left out).
val roles(const DatabaseHandle& h) {
  return guard([&] {
    val out = val::object();
    const std::vector<std::string> names = role_names();
    for (size_t i = 0; i < names.size(); ++i)
      if (int j = get(h).roles.*role_fields()[i]; j >= 0) out.set(names[i], j);
    return out;
  });
}

val clip_names(const DatabaseHandle& h) {
  return guard([&] {
    val out = val::array();
    for (const auto& n : get(h).clip_names) out.call<void>("push", n);
    return out;
  });
}

val bytes(const DatabaseHandle& h) {
  return guard([&] {
    const std::vector<uint8_t> b = serialize_database(get(h));
    return uint8_copy(b.data(), b.size());
  });
}

// Normalized 27-d feature of one frame (copy).
val feature_of(const DatabaseHandle& h, int f) {
  return guard([&] {
    const Database& db = get(h);
    if (f < 0 || f >= db.frames) throw std::out_of_range("feature: frame " + std::to_string(f) + " out of range");
    return float32_copy(db.feature(f), feature::kDims);
  });
}

// All normalized features, frames x 27 (view into wasm memory: the database is immutable).
val features_view(const DatabaseHandle& h) {
  return guard([&] { return view_of(get(h).features.data(), get(h).features.size()); });
}

val feature_mean(const DatabaseHandle& h) {
  return guard([&] { return float32_copy(get(h).feature_mean.data(), feature::kDims); });
}
val feature_scale(const DatabaseHandle& h) {
  return guard([&] { return float32_copy(get(h).feature_scale.data(), feature::kDims); });
}

bool searchable(const DatabaseHandle& h, int f) {
  return guard([&] {
    const Database& db = get(h);
    if (f < 0 || f >= db.frames) throw std::out_of_range("searchable: frame out of range");
    return db.searchable[f] != 0;
  });
}

double memory_bytes(const DatabaseHandle& h) { return guard([&] { return static_cast<double>(get(h).bytes()); }); }

}  // namespace
}  // namespace mmrl::wasm

EMSCRIPTEN_BINDINGS(mmrl_database) {
  using namespace emscripten;
  using namespace mmrl::wasm;
  class_<DatabaseHandle>("Database")
      .class_function("fromBytes", &from_bytes)
      .class_function("synthesize", &synthesize)
      .function("frames", &frames)
      .function("joints", &joints)
      .function("fps", &fps)
      .function("id", &id_hex)
      .function("jointNames", &joint_names)
      .function("jointParents", &joint_parents)
      .function("jointOffsets", &joint_offsets)
      .function("roles", &roles)
      .function("clipNames", &clip_names)
      .function("bytes", &bytes)
      .function("feature", &feature_of)
      .function("features", &features_view)
      .function("featureMean", &feature_mean)
      .function("featureScale", &feature_scale)
      .function("searchable", &searchable)
      .function("memoryBytes", &memory_bytes);
}
