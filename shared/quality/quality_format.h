#pragma once
// The quality report as text (aligned columns, one per controller) and as JSON (eval --json, the
// page's stats). The core has no JSON library: the text is written here.
#include <string>
#include <vector>

#include "shared/quality/arrival_tracker.h"
#include "shared/quality/motion_quality.h"

namespace mmrl {

struct QualityColumn {
  std::string label;
  const MotionQuality* motion = nullptr;
  const ArrivalSummary* arrival = nullptr;  // null: no arrival rows (the data as captured)
};

std::string format_quality_table(const std::vector<QualityColumn>& columns);
std::string motion_quality_json(const MotionQuality& q);
std::string arrival_summary_json(const ArrivalSummary& a);
std::string arrival_run_json(const ArrivalRun& r);

}  // namespace mmrl
