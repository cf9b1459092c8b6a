#pragma once
// The data as captured: every clip of the database played straight from its first frame to its
// last (its own root motion, no search), through the same meter the controllers are measured by.
#include "shared/quality/motion_quality.h"

namespace mmrl {

QualityMeter captured_quality(const Database& db, QualityThresholds thresholds = {});

}  // namespace mmrl
