// The database built from real mocap (CMU subject 16, cmu16 rig): speeds, turns, contacts, foot skating.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "shared/db/database_sources.h"
#include "shared/db/database_stats.h"
#include "test_paths.h"

using namespace mmrl;

namespace {

std::string cmu16_dir() { return test::mocap_dir() + "/cmu16"; }
bool have_cmu16() { return std::filesystem::exists(cmu16_dir() + "/manifest.csv"); }

struct Take {
  std::string description;
  double heading_deg = 0;
};

// manifest.csv: file,frames,fps,duration_s,cmu_description,approx_heading_change_deg,md5 (description may be quoted).
std::map<std::string, Take> read_manifest() {
  std::ifstream in(cmu16_dir() + "/manifest.csv");
  std::map<std::string, Take> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::string cur;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) cols.push_back(cur), cur.clear();
      else cur += ch;
    }
    cols.push_back(cur);
    if (cols.size() < 7) continue;
    std::string name = cols[0].substr(0, cols[0].find('.'));
    out[name] = {cols[4], std::stod(cols[5])};
  }
  return out;
}

const Database& cmu16_db() {
  static std::unique_ptr<Database> db;
  if (!db) db = std::make_unique<Database>(build_database_from_bvh({cmu16_dir()}));
  return *db;
}

int clip_index(const Database& db, const std::string& name) {
  for (size_t c = 0; c < db.clip_names.size(); ++c)
    if (db.clip_names[c] == name) return static_cast<int>(c);
  return -1;
}

}  // namespace

TEST_CASE("cmu16 database builds, mirrored, and reports its figures", "[realdata][db]") {
  if (!have_cmu16()) {
    test::skip("no real mocap at " + cmu16_dir());
    return;
  }
  const Database& db = cmu16_db();
  const auto manifest = read_manifest();
  CHECK(db.clip_names.size() == 2 * manifest.size());
  CHECK(db.fps == 60.0f);
  CHECK(db.frames > 116 * 60 * 2 * 0.9);
  const DatabaseStats s = compute_database_stats(db);
  CHECK(s.searchable > 0);
  CHECK(s.contact_ratio[0] > 0.3);
  CHECK(s.contact_ratio[1] > 0.3);
  std::cout << "cmu16 database: " << s.frames << " frames, " << s.clips << " clips, " << s.joints << " joints, "
            << s.bytes << " bytes (" << s.bytes_per_frame << " per frame); contacts L " << s.contact_ratio[0]
            << " R " << s.contact_ratio[1] << "; foot skating " << s.contact_foot_cm_per_frame << " cm/frame = "
            << s.contact_foot_speed << " m/s\n";
  // Planted feet barely move: a skating figure this low means contacts and the root extraction are sane.
  CHECK(s.contact_foot_speed < 0.15);

  // The file round trip works on real data too.
  std::vector<uint8_t> bytes = serialize_database(db);
  CHECK(deserialize_database(bytes.data(), bytes.size()).id == db.id);
}

TEST_CASE("cmu16 walks move at walking speed", "[realdata][db]") {
  if (!have_cmu16()) {
    test::skip("no real mocap at " + cmu16_dir());
    return;
  }
  const Database& db = cmu16_db();
  int walks = 0;
  for (const auto& [name, take] : read_manifest()) {
    if (take.description != "walk") continue;
    const int c = clip_index(db, name);
    REQUIRE(c >= 0);
    const float v = clip_mean_speed(db, c);
    INFO(name << " mean root speed " << v << " m/s");
    CHECK(v > 0.8f);
    CHECK(v < 2.0f);
    CHECK(clip_mean_speed(db, clip_index(db, name + "_mirror")) == Approx(v).epsilon(1e-3));
    ++walks;
  }
  CHECK(walks >= 6);
}

TEST_CASE("cmu16 90-degree turns turn the root heading by about 90 degrees", "[realdata][db]") {
  if (!have_cmu16()) {
    test::skip("no real mocap at " + cmu16_dir());
    return;
  }
  const Database& db = cmu16_db();
  int turns = 0;
  for (const auto& [name, take] : read_manifest()) {
    const std::string& d = take.description;
    if (d.rfind("walk, 90-degree", 0) != 0) continue;
    const double expect = d.find("left") != std::string::npos ? 90.0 : -90.0;
    const int c = clip_index(db, name);
    REQUIRE(c >= 0);
    const double deg = clip_heading_change(db, c) * 180.0 / M_PI;
    INFO(name << " (" << d << ") turns " << deg << " deg");
    CHECK(std::abs(deg - expect) < 25.0);
    // The mirrored copy turns the other way.
    CHECK(clip_heading_change(db, clip_index(db, name + "_mirror")) * 180.0 / M_PI == Approx(-deg).margin(0.5));
    ++turns;
  }
  CHECK(turns >= 8);
}

TEST_CASE("cmu16 walks alternate their feet", "[realdata][db]") {
  if (!have_cmu16()) {
    test::skip("no real mocap at " + cmu16_dir());
    return;
  }
  const Database& db = cmu16_db();
  int walks = 0;
  for (const auto& [name, take] : read_manifest()) {
    // Straight walks and veers. The 90-degree turns pivot on a foot that slides ~0.3 m/s in the
    // capture itself, above the contact speed threshold, so their contacts legitimately drop out.
    const std::string& d = take.description;
    if (d.rfind("walk", 0) != 0 || d.find("90-degree") != std::string::npos) continue;
    ++walks;
    const int c = clip_index(db, name);
    // Single-support phases in order (each contiguous run of one foot alone on the ground).
    std::vector<int> phases;
    int prev = -1;
    for (int f = db.range_starts[c]; f < db.range_stops[c]; ++f) {
      const auto& k = db.contacts[f];
      const int single = k[0] && !k[1] ? 0 : (!k[0] && k[1] ? 1 : -1);
      if (single >= 0 && single != prev) phases.push_back(single);
      prev = single;
    }
    INFO(name << ": " << phases.size() << " single-support phases");
    CHECK(phases.size() >= 3);
    int repeats = 0;
    for (size_t i = 1; i < phases.size(); ++i) repeats += phases[i] == phases[i - 1];
    CHECK(repeats == 0);
  }
  CHECK(walks >= 12);
}
