#pragma once
#include <cstdlib>
#include <iostream>
#include <string>

namespace mmrl::test {
inline std::string source_dir() { return MMRL_SOURCE_DIR; }
// The CMake cache's MMRL_MOCAP_DIR, or the environment's when set (MMRL_MOCAP_DIR=/none ctest shows the skips).
inline std::string mocap_dir() {
  const char* env = std::getenv("MMRL_MOCAP_DIR");
  return env && *env ? env : MMRL_MOCAP_DIR;
}
// A test whose data set is missing calls this and returns: ctest matches the line
// (SKIP_REGULAR_EXPRESSION, cmake/MmrlModule.cmake) and reports the test skipped, not passed.
inline void skip(const std::string& why) { std::cout << "MMRL_SKIPPED: " << why << std::endl; }
}  // namespace mmrl::test
