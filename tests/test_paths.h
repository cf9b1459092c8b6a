#pragma once
#include <string>

namespace mmrl::test {
inline std::string source_dir() { return MMRL_SOURCE_DIR; }
inline std::string mocap_dir() { return MMRL_MOCAP_DIR; }
}  // namespace mmrl::test
