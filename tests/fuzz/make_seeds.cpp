// Writes the small valid inputs of the committed seed corpora (tests/fuzz/corpus/<target>/) that cannot
// be hand-written: a biped walk as BVH, a tiny database payload, a tiny policy. Run by
// scripts/build-fuzz.sh --make-seeds; the corpora are committed, so this runs only when formats change.
#include <cstdio>
#include <fstream>
#include <string>

#include "bvh/biped.h"
#include "db/test_motion.h"
#include "native/onnx/onnx_export.h"
#include "shared/bvh/bvh_writer.h"
#include "shared/db/database.h"
#include "shared/db/database_payload.h"

using namespace mmrl;

namespace {

void write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  std::printf("wrote %s (%zu bytes)\n", path.c_str(), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  // BVH: 70 frames at 30 fps (enough for searchable frames after resampling), in centimetres.
  const Skeleton s = test::biped();
  write(dir + "/bvh/biped_walk_30fps.bvh", write_bvh(make_bvh_document(s, test::biped_walk(s, 70, 30.0f), 100.0)));
  write(dir + "/bvh/biped_walk_short.bvh", write_bvh(make_bvh_document(s, test::biped_walk(s, 3, 60.0f))));

  // Database payload: a 4-joint leg skeleton, one 70-frame clip.
  Motion m;
  m.skeleton = test::leg_skeleton();
  m.clips.push_back(test::varied_walk(m.skeleton, 70, 0.3f));
  DatabaseBuildOptions o;
  o.mirror = false;
  const std::vector<uint8_t> payload = database_payload(build_database(m, test::leg_roles(), o));
  write(dir + "/database/leg_walk.payload", std::string(payload.begin(), payload.end()));

  // Policy: 4 observations -> 12 actions through one hidden layer of 3, with its checksum.
  onnx_policy::PolicyWeights w;
  w.obs_mean = {0, 0.1f, 0.2f, 0.3f};
  w.obs_std = {1, 2, 3, 4};
  w.obs_clip = 5;
  onnx_policy::DenseLayer a{4, 3, std::vector<float>(12, 0.25f), {0.1f, 0.2f, 0.3f}};
  onnx_policy::DenseLayer b{3, 12, std::vector<float>(36, -0.5f), std::vector<float>(12, 1.0f)};
  w.layers = {a, b};
  w.meta.env = "plane";
  w.meta.observation_layout_json = "{}";
  w.meta.action_layout_json = "{}";
  onnx_policy::export_onnx(w, dir + "/onnx/tiny_policy.onnx");
  std::printf("wrote %s/onnx/tiny_policy.onnx\n", dir.c_str());
  return 0;
}
