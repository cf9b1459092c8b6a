// Gait quality measured on the world joint positions: planted feet, alternation, speeds, cadence,
// flight and double support, turns.
#include <catch2/catch.hpp>

#include <cmath>

#include "synth_fixture.h"

using namespace mmrl;
using namespace mmrl::test;

namespace {

const char* kFeet[] = {"LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase"};

double lowest(const WorldTrack& t, int j) {
  double m = 1e9;
  for (int f = 0; f < t.frames; ++f) m = std::min(m, double(t.at(f, j).y()));
  return m;
}

// Contact: the joint is within `tolerance` of its lowest height and moves less than 1 cm this frame.
std::vector<char> contacts(const WorldTrack& t, int j, double tolerance = 0.015) {
  const double floor = lowest(t, j);
  std::vector<char> c(t.frames, 0);
  for (int f = 1; f < t.frames; ++f)
    c[f] = t.at(f, j).y() < floor + tolerance && (t.at(f, j) - t.at(f - 1, j)).norm() < 0.01;
  return c;
}

bool walking_kind(const std::string& k) { return k == "walk" || k == "curve" || k == "turn"; }

}  // namespace

TEST_CASE("synth feet stay planted during stance", "[synth]") {
  const SynthData& d = default_synth();
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    for (const char* name : kFeet) {
      const int j = t.joint(name);
      const double floor = lowest(t, j);
      INFO(d.clips[c].name << " " << name);
      CHECK(floor == Approx(std::string(name).find("Toe") != std::string::npos ? 0.02 : 0.08).margin(0.01));
      // Near the ground the foot hardly moves; only the frame a foot lands on (run landings are quick)
      // may still carry a little speed.
      int near = 0, fast = 0;
      for (int f = 1; f < t.frames; ++f) {
        if (t.at(f, j).y() >= floor + 0.01) continue;
        ++near;
        if ((t.at(f, j) - t.at(f - 1, j)).norm() >= 0.01) ++fast;
      }
      CHECK(near > t.frames / 4);
      INFO("near-ground frames " << near << ", moving >= 1 cm/frame " << fast);
      CHECK(fast <= near / 40);
      // No slow sliding either: over each contact the joint stays within 1.5 cm of where it landed
      // (the ankle counts once the foot is flat: it legitimately rolls over the heel before that).
      const bool toe = std::string(name).find("Toe") != std::string::npos;
      const std::vector<char> on = contacts(t, j, toe ? 0.015 : 0.003);
      double drift = 0.0;
      for (int f = 1, start = -1; f < t.frames; ++f) {
        if (!on[f]) {
          start = -1;
          continue;
        }
        if (start < 0) start = f;
        drift = std::max(drift, horizontal(t.at(f, j) - t.at(start, j)));
      }
      CHECK(drift < 0.015);
    }
  }
}

TEST_CASE("synth steps alternate left and right at a speed-dependent cadence", "[synth]") {
  const SynthData& d = default_synth();
  int walk_segments = 0, run_segments = 0;
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    const std::vector<char> left = contacts(t, t.joint("LeftToeBase")), right = contacts(t, t.joint("RightToeBase"));
    for (const SynthSegment& s : d.clips[c].segments) {
      const bool run = s.kind == "run" && s.speed >= 2.5;
      const bool walk = s.kind == "walk" && s.speed <= 1.8;
      if (!(run || walk) || s.last - s.first < 150) continue;
      const int from = s.first + 60, to = s.last;  // let speed changes settle
      std::vector<int> order;
      int first_onset = -1, last_onset = -1;
      for (int f = from; f < to; ++f) {
        for (int side = 0; side < 2; ++side) {
          const std::vector<char>& on = side == 0 ? left : right;
          if (on[f] && !on[f - 1] && !on[f - 2]) {
            order.push_back(side);
            if (first_onset < 0) first_onset = f;
            last_onset = f;
          }
        }
      }
      INFO(d.clips[c].name << " " << s.kind << " " << s.first << "-" << s.last << " v " << s.speed);
      REQUIRE(order.size() >= 2);
      for (size_t k = 1; k < order.size(); ++k) CHECK(order[k] != order[k - 1]);
      const double steps_per_s = (order.size() - 1) / ((last_onset - first_onset) / 60.0);
      if (walk) {
        ++walk_segments;
        CHECK(steps_per_s > 1.4);
        CHECK(steps_per_s < 2.2);
      } else {
        ++run_segments;
        CHECK(steps_per_s > 2.5);
        CHECK(steps_per_s < 3.3);
      }
    }
  }
  CHECK(walk_segments >= 10);
  CHECK(run_segments >= 5);
}

TEST_CASE("synth walk and run root speeds are in range", "[synth]") {
  const SynthData& d = default_synth();
  int walks = 0, runs = 0;
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    for (const SynthSegment& s : d.clips[c].segments) {
      if ((s.kind != "walk" && s.kind != "run") || s.last - s.first < 150) continue;
      // Mean over the last second of the segment, once the controller has settled.
      const double v = horizontal(t.at(s.last - 1, 0) - t.at(s.last - 61, 0));
      INFO(d.clips[c].name << " " << s.kind << " " << s.first << "-" << s.last << " target " << s.speed);
      if (s.speed <= 1.8) {
        ++walks;
        CHECK(v > 0.7);
        CHECK(v < 1.9);
      } else {
        ++runs;
        CHECK(v > 2.3);
        CHECK(v < 4.1);
      }
    }
  }
  CHECK(walks >= 10);
  CHECK(runs >= 5);
}

TEST_CASE("synth runs have flight, walks have double support", "[synth]") {
  const SynthData& d = default_synth();
  int flight = 0, run_frames = 0, double_support = 0, walk_frames = 0;
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    const int lt = t.joint("LeftToeBase"), rt = t.joint("RightToeBase");
    const double floor_l = lowest(t, lt), floor_r = lowest(t, rt);
    for (const SynthSegment& s : d.clips[c].segments) {
      if (s.last - s.first < 150) continue;
      const bool run = s.kind == "run" && s.speed >= 2.5, walk = walking_kind(s.kind) && s.speed <= 1.8;
      for (int f = s.first + 60; f < s.last; ++f) {
        const bool l_down = t.at(f, lt).y() < floor_l + 0.02, r_down = t.at(f, rt).y() < floor_r + 0.02;
        if (run) {
          ++run_frames;
          flight += !l_down && !r_down;
        } else if (walk) {
          ++walk_frames;
          double_support += l_down && r_down;
        }
      }
    }
  }
  REQUIRE(run_frames > 600);
  REQUIRE(walk_frames > 3000);
  CHECK(flight > run_frames / 20);
  CHECK(double_support > walk_frames / 20);
}

TEST_CASE("synth turns change the heading by the commanded angle", "[synth]") {
  const SynthData& d = default_synth();
  int checked = 0;
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    for (const SynthSegment& s : d.clips[c].segments) {
      if (s.first < 60 || s.last - s.first < 120) continue;
      // After a curve the facing still lags its goal when the turn starts; skip those.
      if (&s != &d.clips[c].segments.front() && (&s - 1)->kind == "curve") continue;
      double change;
      if (s.kind == "turn") {
        // Direction of travel over half a second before and at the end of the turn.
        const Vec3 before = t.at(s.first, 0) - t.at(s.first - 30, 0), after = t.at(s.last - 1, 0) - t.at(s.last - 31, 0);
        change = angle_diff(std::atan2(after.x(), after.z()), std::atan2(before.x(), before.z()));
      } else if (s.kind == "spot_turn") {
        change = angle_diff(hips_heading(t, s.last - 1), hips_heading(t, s.first));
      } else {
        continue;
      }
      // A half turn reads as +-180 either way.
      if (std::abs(s.turn_deg) > 170.0 && change * s.turn_deg < 0) change += s.turn_deg > 0 ? 2 * M_PI : -2 * M_PI;
      INFO(d.clips[c].name << " " << s.kind << " " << s.first << "-" << s.last << " commanded " << s.turn_deg);
      CHECK(change * 180.0 / M_PI == Approx(s.turn_deg).margin(s.kind == "turn" ? 20.0 : 10.0));
      ++checked;
      if (std::abs(std::abs(s.turn_deg) - 90.0) < 1.0) ++checked;
    }
  }
  CHECK(checked >= 15);
}

TEST_CASE("synth stands still with both feet down when idle", "[synth]") {
  const SynthData& d = default_synth();
  for (size_t c = 0; c < d.clips.size(); ++c) {
    const WorldTrack& t = d.tracks[c];
    const int la = t.joint("LeftFoot"), ra = t.joint("RightFoot");
    for (const SynthSegment& s : d.clips[c].segments) {
      if (s.kind != "idle" || s.first != 0) continue;  // every clip starts from standing
      for (int f = 1; f < std::min(s.last, 60); ++f) {
        CHECK((t.at(f, la) - t.at(f - 1, la)).norm() < 1e-4);
        CHECK((t.at(f, ra) - t.at(f - 1, ra)).norm() < 1e-4);
      }
      // ...while the body keeps breathing and shifting its weight.
      CHECK((t.at(std::min(s.last, 60) - 1, t.joint("Head")) - t.at(0, t.joint("Head"))).norm() > 1e-4);
    }
  }
}
