#pragma once
// What the JS objects hold. Shared ownership keeps a database alive while an index or a
// character built on it exists, whatever order the page calls delete() in.
#include <memory>

#include "shared/db/database.h"
#include "shared/search/search.h"

namespace mmrl::wasm {

struct DatabaseHandle {
  std::shared_ptr<const Database> db;
};

struct IndexHandle {
  std::shared_ptr<const Database> db;
  std::shared_ptr<const SearchIndex> index;
};

}  // namespace mmrl::wasm
