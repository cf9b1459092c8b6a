// Database sources: the synthesized default data and BVH files through the importer.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>

#include "shared/bvh/bvh_writer.h"
#include "shared/db/database_sources.h"
#include "shared/db/database_stats.h"
#include "shared/synth/synthesizer.h"

using namespace mmrl;

TEST_CASE("default database from the synthesizer", "[db][sources]") {
  Database db = build_default_database(7, 0.2, true);
  REQUIRE(db.frames > 0);
  CHECK(db.frames % 2 == 0);
  CHECK(db.clip_names.size() % 2 == 0);
  CHECK(std::abs(db.frames - 0.2 * 60 * 60 * 2) < 0.1 * 0.2 * 60 * 60 * 2);
  CHECK(db.joints() == synth_skeleton().size() + 1);
  DatabaseStats s = compute_database_stats(db);
  CHECK(s.searchable > db.frames / 2);
  CHECK(s.contact_ratio[0] > 0.2);
  CHECK(s.contact_ratio[1] > 0.2);
  Database same = build_default_database(7, 0.2, true);
  CHECK(same.id == db.id);
  CHECK(build_default_database(8, 0.2, true).id != db.id);
  CHECK_THROWS(build_default_database(7, 0.0, true));
}

TEST_CASE("database from BVH files and directories", "[db][sources]") {
  SynthOptions so;
  so.seed = 3;
  so.minutes = 0.4;
  so.clip_seconds = 10;
  auto clips = synthesize_locomotion(so);
  REQUIRE(clips.size() >= 2);
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "mmrl_db_sources_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (size_t i = 0; i < 2; ++i) save_bvh_file((dir / (clips[i].name + ".bvh")).string(), clips[i].bvh);

  Database db = build_database_from_bvh({dir.string()}, {}, DatabaseBuildOptions{false});
  CHECK(db.clip_names.size() == 2);
  CHECK(db.frames > 600);
  CHECK_THROWS_WITH(build_database_from_bvh({(dir / "missing.bvh").string()}), Catch::Contains("no such file"));
  fs::create_directories(dir / "empty");
  CHECK_THROWS_WITH(build_database_from_bvh({(dir / "empty").string()}), Catch::Contains("no .bvh files"));
  fs::remove_all(dir);
}
