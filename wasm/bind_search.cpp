// JS class SearchIndex (+ brute force) over a Database.
#include <chrono>
#include <memory>
#include <stdexcept>

#include <emscripten/bind.h>

#include "shared/search/search.h"
#include "wasm/handles.h"
#include "wasm/js_arrays.h"
#include "wasm/js_error.h"
#include "shared/search/search_benchmark.h"

namespace mmrl::wasm {
namespace {

IndexHandle make_index(const DatabaseHandle& db) {
  return guard([&] {
    if (!db.db) throw std::runtime_error("SearchIndex: database is empty");
    return IndexHandle{db.db, std::make_shared<const SearchIndex>(*db.db)};
  });
}

const SearchIndex& get(const IndexHandle& h) {
  if (!h.index) throw std::runtime_error("search index is empty");
  return *h.index;
}

val result_to_js(const SearchResult& r) {
  val out = val::object();
  out.set("frame", r.frame);
  out.set("cost", r.cost);
  return out;
}

val search(const IndexHandle& h, const val& query) {
  return guard([&] {
    const std::vector<float> q = floats_from_js(query, feature::kDims, "search query");
    return result_to_js(get(h).search(q.data()));
  });
}

val search_brute(const DatabaseHandle& db, const val& query) {
  return guard([&] {
    if (!db.db) throw std::runtime_error("searchBruteForce: database is empty");
    const std::vector<float> q = floats_from_js(query, feature::kDims, "search query");
    return result_to_js(search_brute_force(*db.db, q.data()));
  });
}

// queries: n*27 numbers -> {frames: Int32Array(n), costs: Float32Array(n)}
val search_batch(const IndexHandle& h, const val& queries) {
  return guard([&] {
    const std::vector<float> q = floats_from_js(queries, -1, "search batch");
    if (q.empty() || q.size() % feature::kDims != 0) throw std::invalid_argument("search batch: length must be n*27");
    const int n = static_cast<int>(q.size() / feature::kDims);
    std::vector<SearchResult> res(n);
    get(h).search_batch(q.data(), n, res.data());
    std::vector<int32_t> frames(n);
    std::vector<float> costs(n);
    for (int i = 0; i < n; ++i) frames[i] = res[i].frame, costs[i] = res[i].cost;
    val out = val::object();
    out.set("frames", int32_copy(frames.data(), n));
    out.set("costs", float32_copy(costs.data(), n));
    return out;
  });
}

val timing(const IndexHandle& h, int n, double seed) {
  return guard([&] {
    const SearchIndex& index = get(h);
    const SearchTiming t = time_search(*h.db, index, realistic_queries(*h.db, n, seed_from_js(seed)));
    val out = val::object();
    out.set("queries", t.queries);
    out.set("usBrute", t.brute_us);
    out.set("usIndex", t.index_us);
    out.set("usBatch", t.batch_us);
    out.set("mismatches", t.mismatches);
    return out;
  });
}
val timing_default(const IndexHandle& h, int n) { return timing(h, n, 1); }

double memory_bytes(const IndexHandle& h) { return guard([&] { return static_cast<double>(get(h).bytes()); }); }

}  // namespace
}  // namespace mmrl::wasm

EMSCRIPTEN_BINDINGS(mmrl_search) {
  using namespace emscripten;
  using namespace mmrl::wasm;
  class_<IndexHandle>("SearchIndex")
      .constructor(&make_index)
      .function("search", &search)
      .function("searchBatch", &search_batch)
      .function("searchTiming", &timing_default)
      .function("searchTimingSeeded", &timing)
      .function("memoryBytes", &memory_bytes);
  function("searchBruteForce", &search_brute);
}
