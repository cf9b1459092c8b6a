#include "shared/anim/skeleton.h"

namespace mmrl {

int Skeleton::find(const std::string& name) const {
  for (int j = 0; j < size(); ++j)
    if (names[j] == name) return j;
  return -1;
}

}  // namespace mmrl
