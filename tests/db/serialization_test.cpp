// The binary database file: exact round trip, and every kind of corruption throws with a message.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "shared/db/database.h"
#include "shared/db/database_annex.h"
#include "small_db.h"

using namespace mmrl;

namespace {

using test::small_db;

template <class T>
bool same_quats(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].coeffs() != b[i].coeffs()) return false;
  return true;
}

void require_equal(const Database& a, const Database& b) {
  CHECK(a.fps == b.fps);
  CHECK(a.skeleton.names == b.skeleton.names);
  CHECK(a.skeleton.parents == b.skeleton.parents);
  CHECK(a.skeleton.offsets == b.skeleton.offsets);
  CHECK(a.roles.hips == b.roles.hips);
  CHECK(a.roles.left_foot == b.roles.left_foot);
  CHECK(a.roles.right_toe == b.roles.right_toe);
  CHECK(a.roles.head == b.roles.head);
  CHECK(a.frames == b.frames);
  CHECK(a.clip_names == b.clip_names);
  CHECK(a.range_starts == b.range_starts);
  CHECK(a.range_stops == b.range_stops);
  CHECK(same_quats(a.rotations, b.rotations));
  CHECK(same_quats(a.root_rotations, b.root_rotations));
  CHECK(a.hip_positions == b.hip_positions);
  CHECK(a.root_positions == b.root_positions);
  CHECK(a.root_velocities == b.root_velocities);
  CHECK(a.root_angular_velocities == b.root_angular_velocities);
  CHECK(a.contacts == b.contacts);
  CHECK(a.features == b.features);
  CHECK(a.feature_mean == b.feature_mean);
  CHECK(a.feature_scale == b.feature_scale);
  CHECK(a.block_weights == b.block_weights);
  CHECK(a.feature_min == b.feature_min);
  CHECK(a.feature_max == b.feature_max);
  CHECK(a.searchable == b.searchable);
  CHECK(a.id == b.id);
}

std::string load_error(const std::vector<uint8_t>& bytes) {
  try {
    deserialize_database(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("serialize/deserialize round trip is exact", "[db][io]") {
  Database db = small_db();
  std::vector<uint8_t> bytes = serialize_database(db);
  CHECK(std::string(bytes.begin(), bytes.begin() + 6) == "MMRLDB");
  Database back = deserialize_database(bytes.data(), bytes.size());
  require_equal(db, back);
  CHECK(serialize_database(back) == bytes);
}

TEST_CASE("save/load through a file", "[db][io]") {
  Database db = small_db();
  const std::string path = "db_io_test.mmrldb";
  save_database(path, db);
  Database back = load_database(path);
  require_equal(db, back);
  std::remove(path.c_str());
  CHECK_THROWS_WITH(load_database("/nonexistent/nothing.mmrldb"), Catch::Contains("cannot open"));
}

TEST_CASE("the id is a content hash", "[db][io]") {
  Database a = small_db(), b = small_db();
  CHECK(a.id != 0);
  CHECK(a.id == b.id);  // deterministic build
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::varied_walk(m.skeleton, 200, 0.2f));
  DatabaseBuildOptions o;
  o.mirror = false;
  CHECK(build_database(m, test::leg_roles(), o).id != a.id);
}

TEST_CASE("corrupted files throw with a clear message", "[db][io]") {
  const std::vector<uint8_t> good = serialize_database(small_db());

  auto flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  CHECK_THAT(load_error(flipped), Catch::Contains("checksum"));

  auto checksum = good;
  checksum.back() ^= 0x01;
  CHECK_THAT(load_error(checksum), Catch::Contains("checksum"));

  for (size_t keep : {size_t(0), size_t(3), size_t(8), size_t(17), good.size() / 3, good.size() - 1}) {
    INFO("truncated to " << keep);
    std::vector<uint8_t> t(good.begin(), good.begin() + keep);
    std::string e = load_error(t);
    CHECK(e != "(no error)");
    if (keep >= 18) CHECK_THAT(e, Catch::Contains("truncated"));
  }

  auto magic = good;
  magic[0] = 'X';
  CHECK_THAT(load_error(magic), Catch::Contains("magic"));

  auto version = good;
  version[6] = 99;
  CHECK_THAT(load_error(version), Catch::Contains("version 99"));

  auto extra = good;
  extra.push_back(0);
  CHECK_THAT(load_error(extra), Catch::Contains("unexpected bytes"));

  CHECK_THROWS_AS(deserialize_database(nullptr, 0), std::runtime_error);
}

TEST_CASE("inconsistent sizes inside a valid checksum are rejected", "[db][io]") {
  // Break the payload, then re-seal it with a correct checksum: the parser's own checks must catch it.
  Database db = small_db();
  Database bad_ranges = db;
  bad_ranges.range_stops[0] += 1;
  auto b1 = serialize_database(bad_ranges);
  CHECK_THAT(load_error(b1), Catch::Contains("range"));

  Database bad_parent = db;
  bad_parent.skeleton.parents[3] = 7;
  auto b2 = serialize_database(bad_parent);
  CHECK_THAT(load_error(b2), Catch::Contains("parent"));

  Database short_arrays = db;
  short_arrays.features.resize(10);
  CHECK_THROWS_WITH(serialize_database(short_arrays), Catch::Contains("inconsistent"));
}

TEST_CASE("the annex carries provenance and the upper-body roles, outside the id, and version 1 files still load", "[db][io]") {
  Database db = small_db();
  const uint64_t id = db.id;
  db.provenance = {{"cmu16", {"frame 3: root popped 0.40 m (24 m/s); root path repaired"}}, {"synth", {}}};
  db.roles.left_hand = 2;
  const std::vector<uint8_t> bytes = serialize_database(db);
  const Database back = deserialize_database(bytes.data(), bytes.size());
  CHECK(back.id == id);  // describing the data better never unties its policies
  REQUIRE(back.provenance.size() == 2);
  CHECK(back.provenance[0].source == "cmu16");
  CHECK(back.provenance[0].notes == db.provenance[0].notes);
  CHECK(back.provenance[1].notes.empty());
  CHECK(back.roles.left_hand == 2);
  CHECK(back.roles.right_hand == -1);
  CHECK(serialize_database(back) == bytes);

  // Version 1: the same payload and checksum, no annex.
  const size_t payload = bytes.size() - 6 - 4 - 8 - 8 - 8 - 8 - database_annex(db).size();
  std::vector<uint8_t> v1(bytes.begin(), bytes.begin() + 6 + 4 + 8 + payload + 8);
  v1[6] = 1;
  const Database old = deserialize_database(v1.data(), v1.size());
  CHECK(old.id == id);
  CHECK(old.provenance.empty());
  CHECK(old.roles.left_hand == -1);

  // A damaged annex is refused like any other damage.
  auto flipped = bytes;
  flipped[bytes.size() - 12] ^= 0x40;
  CHECK_THAT(load_error(flipped), Catch::Contains("annex checksum"));
  Database wrong = db;
  wrong.provenance.pop_back();
  CHECK_THROWS_WITH(serialize_database(wrong), Catch::Contains("provenance"));
}
