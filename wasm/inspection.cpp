#include "wasm/inspection.h"

#include <stdexcept>

#include "shared/db/features.h"
#include "shared/pose/frame_skin.h"
#include "shared/pose/skinning.h"
#include "shared/search/candidates.h"
#include "wasm/js_arrays.h"

namespace mmrl::wasm {

val block_costs_of(const float* query27, const float* feature27) {
  const BlockCosts b = block_costs(query27, feature27);
  return float32_copy(b.data(), b.size());
}

void set_inspection(val& out, const Database& db, const std::vector<Vec3>& rest, const float* query27, int k,
                    int min_gap, const Quat& root_rotation, const Vec3& root_position) {
  if (k < 1 || k > 64) throw std::invalid_argument("inspect: k must be in 1..64");
  const std::vector<Candidate> cands = best_candidates(db, query27, k, min_gap);
  out.set("query", float32_copy(query27, feature::kDims));
  val list = val::array();
  const size_t per = static_cast<size_t>(db.joints()) * kSkinFloats;
  std::vector<float> ghosts(per * cands.size());
  for (size_t i = 0; i < cands.size(); ++i) {
    val c = val::object();
    c.set("frame", cands[i].frame);
    c.set("cost", cands[i].cost);
    c.set("blocks", float32_copy(cands[i].blocks.data(), cands[i].blocks.size()));
    list.call<void>("push", c);
    frame_skin(db, rest, cands[i].frame, root_rotation, root_position, &ghosts[per * i]);
  }
  out.set("candidates", list);
  out.set("ghosts", float32_copy(ghosts.data(), ghosts.size()));
}

}  // namespace mmrl::wasm
