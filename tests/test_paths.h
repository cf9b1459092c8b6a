#pragma once
#include <iostream>
#include <string>

namespace mmrl::test {
inline std::string source_dir() { return MMRL_SOURCE_DIR; }
inline std::string mocap_dir() { return MMRL_MOCAP_DIR; }
// A test whose data set is missing calls this and returns: ctest matches the line
// (SKIP_REGULAR_EXPRESSION, cmake/MmrlModule.cmake) and reports the test skipped, not passed.
inline void skip(const std::string& why) { std::cout << "MMRL_SKIPPED: " << why << std::endl; }
}  // namespace mmrl::test
