// The shared parts of one RL step (matching_step.h).
#include <stdexcept>
#include <string>

#include "shared/env/matching_step.h"

namespace mmrl {

bool begin_matching_step(const Database& db, const Matcher& matcher, const float* action, float* t12,
                         float* query27, StepInfo& info) {
  info = StepInfo{};
  if (!sanitize_action(db, action, t12)) {
    info.action_invalid = true;
    return false;
  }
  matcher.build_query(t12, query27);
  return true;
}

void apply_search_result(const Database& db, Matcher& matcher, const SearchResult& result, const float* query27,
                         const StepInfo& info, const char* task) {
  if (info.action_invalid) return;
  if (result.frame < 0 || result.frame >= db.frames)
    throw std::runtime_error(std::string(task) + "::end_step: search returned no valid frame (" +
                             std::to_string(result.frame) + ")");
  // The batched search knows nothing of the frame playing: the matcher decides as its own search
  // does (no rewind, the frame playing kept when nothing beats it).
  matcher.take_search_result(result, query27);
}

}  // namespace mmrl
