// Skeleton, clip layout, determinism, numeric sanity of the synthesized data.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "shared/bvh/bvh_writer.h"
#include "synth_fixture.h"

using namespace mmrl;
using namespace mmrl::test;

TEST_CASE("synth skeleton is an adult MotionBuilder-style rig facing +Z", "[synth]") {
  const Skeleton s = synth_skeleton();
  REQUIRE(s.size() >= 20);
  for (const char* n : {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm",
                        "LeftHand", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "LeftUpLeg", "LeftLeg",
                        "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"})
    CHECK(s.find(n) >= 0);
  for (int j = 0; j < s.size(); ++j) {
    CHECK(s.parents[j] < j);
    const std::string& n = s.names[j];
    if (n.rfind("Left", 0) != 0) continue;
    const int m = s.find("Right" + n.substr(4));
    REQUIRE(m >= 0);
    CHECK(s.offsets[m].x() == Approx(-s.offsets[j].x()));
    CHECK(s.offsets[m].y() == Approx(s.offsets[j].y()));
    CHECK(s.offsets[m].z() == Approx(s.offsets[j].z()));
  }
  // Rest pose: +X is the left, toes point +Z, head top ~1.75 m, ankles just above the floor.
  std::vector<Vec3> lp(s.offsets), wp(s.size());
  std::vector<Quat> lr(s.size(), Quat::Identity()), wr(s.size());
  forward_kinematics(s, lp.data(), lr.data(), wp.data(), wr.data());
  CHECK(wp[s.find("LeftHand")].x() > 0.5f);
  CHECK(wp[s.find("LeftToeBase")].z() > wp[s.find("LeftFoot")].z());
  CHECK(wp[s.find("Head")].y() + 0.18f == Approx(1.75f).margin(0.03f));
  CHECK(wp[s.find("LeftFoot")].y() == Approx(0.08f).margin(0.01f));
}

TEST_CASE("synth default data: at least 10 minutes in 10-20 clips at 60 fps", "[synth]") {
  const SynthData& d = default_synth();
  REQUIRE(d.clips.size() >= 10);
  REQUIRE(d.clips.size() <= 20);
  double seconds = 0.0;
  std::set<std::string> names;
  for (const SynthClip& c : d.clips) {
    CHECK(c.bvh.frame_time == Approx(1.0 / 60.0));
    CHECK(c.bvh.frames * c.bvh.frame_time >= 10.0);
    CHECK(c.bvh.frames * c.bvh.frame_time <= 60.0);
    CHECK(names.insert(c.name).second);
    CHECK(c.bvh.joints.size() >= 20u);
    seconds += c.bvh.frames * c.bvh.frame_time;
  }
  CHECK(seconds >= 600.0);
  for (const char* n : {"starts_stops", "turns", "spot_turns", "run"}) CHECK(names.count(n) == 1);
}

TEST_CASE("synth is deterministic for a seed and varies with it", "[synth]") {
  SynthOptions o;
  o.minutes = 1.0;
  o.seed = 7;
  const auto a = synthesize_locomotion(o), b = synthesize_locomotion(o);
  o.seed = 8;
  const auto c = synthesize_locomotion(o);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() == c.size());
  bool any_difference = false;
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(write_bvh(a[i].bvh) == write_bvh(b[i].bvh));
    if (write_bvh(a[i].bvh) != write_bvh(c[i].bvh)) any_difference = true;
  }
  CHECK(any_difference);
}

TEST_CASE("synth honours the requested length", "[synth]") {
  SynthOptions o;
  o.minutes = 2.5;
  double seconds = 0.0;
  for (const SynthClip& c : synthesize_locomotion(o)) seconds += c.bvh.frames * c.bvh.frame_time;
  CHECK(seconds == Approx(150.0).margin(1.0));
}

TEST_CASE("synth rejects bad options with a message", "[synth]") {
  SynthOptions o;
  o.minutes = 0.0;
  CHECK_THROWS_WITH(synthesize_locomotion(o), Catch::Contains("minutes"));
  o.minutes = std::nan("");
  CHECK_THROWS_WITH(synthesize_locomotion(o), Catch::Contains("minutes"));
  o.minutes = 1.0;
  o.fps = 0.0;
  CHECK_THROWS_WITH(synthesize_locomotion(o), Catch::Contains("fps"));
}

TEST_CASE("synth poses are finite with constant bone lengths", "[synth]") {
  const SynthData& d = default_synth();
  for (size_t c = 0; c < d.clips.size(); ++c) {
    for (double v : d.clips[c].bvh.data) REQUIRE(std::isfinite(v));
    const WorldTrack& t = d.tracks[c];
    const Skeleton& s = t.skeleton;
    double worst = 0.0;
    for (int f = 0; f < t.frames; f += 7)
      for (int j = 1; j < s.size(); ++j)
        worst = std::max(worst, std::abs(double((t.at(f, j) - t.at(f, s.parents[j])).norm() - s.offsets[j].norm())));
    CHECK(worst < 1e-4);
  }
}

TEST_CASE("synth hips stay at adult walking height", "[synth]") {
  const SynthData& d = default_synth();
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    for (const SynthSegment& s : d.clips[c].segments) {
      if (s.last - s.first < 120 || (s.kind != "walk" && s.kind != "idle" && s.kind != "run")) continue;
      double sum = 0.0, lo = 9.0, hi = 0.0;
      for (int f = s.first; f < s.last; ++f) {
        const double h = t.at(f, 0).y();
        sum += h;
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
      const double mean = sum / (s.last - s.first);
      INFO(d.clips[c].name << " " << s.kind << " frames " << s.first << "-" << s.last);
      CHECK(mean > 0.85);
      CHECK(mean < 1.0);
      CHECK(lo > (s.kind == "run" ? 0.68 : 0.72));  // runners sink into stance
      CHECK(hi < 1.01);
    }
  }
}
