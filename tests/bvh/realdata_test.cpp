#include <catch2/catch.hpp>

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "shared/anim/kinematics.h"
#include "shared/bvh/bvh_import.h"
#include "shared/bvh/bvh_parser.h"
#include "shared/bvh/bvh_writer.h"
#include "test_paths.h"

using namespace mmrl;

namespace {

std::vector<std::string> bvh_files(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".bvh") out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool have_mocap() {
  struct stat st;
  if (stat(test::mocap_dir().c_str(), &st) != 0) {
    test::skip("real mocap folder " + test::mocap_dir() + " is absent");
    return false;
  }
  return true;
}

std::string stem(const std::string& path) {
  std::string n = path.substr(path.find_last_of('/') + 1);
  return n.substr(0, n.size() - 4);
}

std::vector<float> hip_heights(const ImportedClip& ic) {
  const int J = ic.skeleton.size();
  std::vector<Vec3> p(J);
  std::vector<Quat> q(J);
  std::vector<float> h;
  for (int f = 0; f < ic.clip.frames; ++f) {
    clip_world_pose(ic.skeleton, ic.clip, f, p.data(), q.data());
    h.push_back(p[ic.roles.hips].y());
  }
  return h;
}

float median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Folder {
  const char* name;
  int files;
  int joints;
  double scale;
  int dropped_reference;
};

}  // namespace

TEST_CASE("every real file imports: 60 fps, metres, Y up, roles complete, hips at adult height", "[bvh][realdata]") {
  if (!have_mocap()) return;
  for (Folder folder : {Folder{"cmu16", 49, 19, 0.01, 0}, Folder{"cmu-mb", 40, 31, 0.056444, 1}}) {
    std::vector<std::string> files = bvh_files(test::mocap_dir() + "/" + folder.name);
    CHECK(static_cast<int>(files.size()) == folder.files);
    std::vector<float> all_heights;
    std::map<std::string, int> broken;
    for (const std::string& path : files) {
      INFO(path);
      ImportedClip ic = import_bvh_file(path);
      CHECK(ic.clip.name == stem(path));
      CHECK(ic.skeleton.size() == folder.joints);  // End Sites gone
      CHECK(ic.clip.fps == 60.0f);
      CHECK(ic.clip.frames == ic.report.frames_out);
      CHECK(ic.clip.frames > 30);
      CHECK(ic.report.scale == Approx(folder.scale));
      CHECK(ic.report.up == UpAxis::Y);
      CHECK(ic.roles.complete());
      CHECK(ic.report.dropped_reference == folder.dropped_reference);
      broken[stem(path)] = ic.report.dropped_broken;
      std::vector<float> h = hip_heights(ic);
      // Per clip: subject 16 runs crouched (medians down to 0.77 m), so the per-clip band is wider than
      // the per-folder one below.
      CHECK(median(h) > 0.7f);
      CHECK(median(h) < 1.15f);
      all_heights.insert(all_heights.end(), h.begin(), h.end());
      CHECK(mirror_asymmetry(ic.skeleton) < 0.05f);  // metres; cgspeed skeletons are nearly symmetric
    }
    INFO(folder.name);
    CHECK(median(all_heights) > 0.8f);
    CHECK(median(all_heights) < 1.1f);
    if (std::string(folder.name) == "cmu-mb") {
      CHECK(broken["07_12"] >= 1);  // frame 1 all zeros
      CHECK(broken["09_10"] >= 4);  // frames 1-4 all zeros
      CHECK(broken["08_07"] > 0);   // frozen start
      int others = 0;
      for (auto& [name, n] : broken)
        if (name != "07_12" && name != "09_10" && name != "08_07") others += n;
      CHECK(others == 0);
    } else {
      for (auto& [name, n] : broken) CHECK(n == 0);
    }
  }
}

TEST_CASE("cmu-mb: the T-pose frame is gone and the first kept frame continues smoothly", "[bvh][realdata]") {
  if (!have_mocap()) return;
  for (const char* take : {"02_01", "07_12", "08_07", "09_10"}) {
    INFO(take);
    std::string path = test::mocap_dir() + "/cmu-mb/" + take + ".bvh";
    ImportedClip ic = import_bvh_file(path);
    // Without removal the first frames jump; with it the first step is like any later step.
    const int J = ic.skeleton.size();
    auto step = [&](int f) {
      float d = 0;
      for (int j = 0; j < J; ++j) d = std::max(d, ic.clip.rotation(f, j, J).angularDistance(ic.clip.rotation(f + 1, j, J)));
      return d;
    };
    float later = 0;
    for (int f = 1; f < 30; ++f) later = std::max(later, step(f));
    CHECK(step(0) <= 1.5f * later + 1e-3f);
    // Hips never sit at the origin (the all-zero glitch rows).
    std::vector<float> h = hip_heights(ic);
    CHECK(*std::min_element(h.begin(), h.end()) > 0.6f);
  }
}

TEST_CASE("a real file survives write -> parse and mirroring twice", "[bvh][realdata]") {
  if (!have_mocap()) return;
  BvhDocument d = load_bvh_file(test::mocap_dir() + "/cmu16/16_11.bvh");
  BvhDocument back = parse_bvh(write_bvh(d), "16_11 written");
  REQUIRE(back.data.size() == d.data.size());
  for (size_t i = 0; i < d.data.size(); ++i) CHECK(back.data[i] == Approx(d.data[i]).margin(1e-6));
  ImportedClip ic = import_bvh(d, "16_11");
  Clip twice = mirror_clip(ic.skeleton, mirror_clip(ic.skeleton, ic.clip));
  for (size_t i = 0; i < twice.rotations.size(); ++i) CHECK(twice.rotations[i].angularDistance(ic.clip.rotations[i]) < 1e-5f);
  std::vector<int> m = mirror_map(ic.skeleton);
  CHECK(ic.skeleton.names[m[ic.roles.left_foot]] == "rfoot");
}
