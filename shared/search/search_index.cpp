// Exact nearest-neighbour index: a binary tree of tight axis-aligned boxes over the searchable
// frames (split on the dimension of largest variance, leaves of kLeaf frames). Leaves store their
// features transposed ([dim][point]) so one leaf's costs vectorize across points while each point's
// cost is still summed in dimension order, exactly like search_brute_force.
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "shared/search/input_checks.h"
#include "shared/search/search.h"

namespace mmrl {
namespace {

constexpr int kDims = feature::kDims;
#ifndef MMRL_LEAF
#define MMRL_LEAF 32
#endif
constexpr int kLeaf = MMRL_LEAF;  // frames per leaf
#ifndef MMRL_EARLY
#define MMRL_EARLY 15
#endif
constexpr int kEarlyExitDim = MMRL_EARLY;  // leaf scans check for an early out after this many dims
constexpr int kBoxDims = 28;    // box bounds padded to a multiple of 4 (pad dim is 0..0)
constexpr float kPadValue = 1e18f;  // unused leaf slots: huge but finite cost, never chosen

using Box = Eigen::Array<float, kBoxDims, 1>;

// The index arrays (SearchIndex::Impl is private, so the helpers below work on this base).
struct IndexData {
  struct Node {
    int left = -1, right = -1;  // children (internal nodes)
    int leaf = -1;              // leaf number (leaves)
  };
  std::vector<Node> nodes;        // nodes[0] is the root
  std::vector<float> lo, hi;      // nodes * kBoxDims
  std::vector<float> leaf_data;   // leaves * kDims * kLeaf, transposed per leaf
  std::vector<int> leaf_frames;   // leaves * kLeaf, -1 for padding
  int count = 0;                  // frames indexed
};
using Impl = IndexData;

struct Builder {
  const Database& db;
  Impl& impl;
  std::vector<int>& ids;

  int build(int begin, int end) {
    const int node = static_cast<int>(impl.nodes.size());
    impl.nodes.emplace_back();
    impl.lo.resize(impl.lo.size() + kBoxDims, 0.0f);
    impl.hi.resize(impl.hi.size() + kBoxDims, 0.0f);
    float* lo = &impl.lo[static_cast<size_t>(node) * kBoxDims];
    float* hi = &impl.hi[static_cast<size_t>(node) * kBoxDims];
    for (int d = 0; d < kDims; ++d) lo[d] = std::numeric_limits<float>::infinity(), hi[d] = -lo[d];
    double mean[kDims] = {}, sq[kDims] = {};
    for (int i = begin; i < end; ++i) {
      const float* x = db.feature(ids[i]);
      for (int d = 0; d < kDims; ++d) {
        lo[d] = std::min(lo[d], x[d]);
        hi[d] = std::max(hi[d], x[d]);
        mean[d] += x[d];
        sq[d] += double(x[d]) * x[d];
      }
    }
    const int n = end - begin;
    if (n <= kLeaf) {
      make_leaf(node, begin, end);
      return node;
    }
    int split = 0;
    double best_var = -1.0;
    for (int d = 0; d < kDims; ++d) {
      double var = sq[d] / n - (mean[d] / n) * (mean[d] / n);
      if (var > best_var) best_var = var, split = d;
    }
    // Left gets a whole number of full leaves so nearly every leaf is full.
    const int leaves = (n + kLeaf - 1) / kLeaf;
    const int mid = begin + kLeaf * ((leaves + 1) / 2);
    std::nth_element(ids.begin() + begin, ids.begin() + mid, ids.begin() + end, [&](int a, int b) {
      float va = db.feature(a)[split], vb = db.feature(b)[split];
      return va < vb || (va == vb && a < b);
    });
    int left = build(begin, mid);
    int right = build(mid, end);
    impl.nodes[node].left = left;
    impl.nodes[node].right = right;
    return node;
  }

  void make_leaf(int node, int begin, int end) {
    const int leaf = static_cast<int>(impl.leaf_frames.size() / kLeaf);
    impl.nodes[node].leaf = leaf;
    impl.leaf_frames.resize(impl.leaf_frames.size() + kLeaf, -1);
    impl.leaf_data.resize(impl.leaf_data.size() + kDims * kLeaf, kPadValue);
    // Keep frames in time order inside a leaf so ties resolve towards the lower frame.
    std::sort(ids.begin() + begin, ids.begin() + end);
    float* data = &impl.leaf_data[static_cast<size_t>(leaf) * kDims * kLeaf];
    int* frames = &impl.leaf_frames[static_cast<size_t>(leaf) * kLeaf];
    for (int p = 0; p < end - begin; ++p) {
      frames[p] = ids[begin + p];
      const float* x = db.feature(ids[begin + p]);
      for (int d = 0; d < kDims; ++d) data[d * kLeaf + p] = x[d];
    }
  }
};

// Lower bound of the cost from q to any point in the node's box.
inline float box_cost(const Impl& impl, int node, const Box& q) {
  Eigen::Map<const Box> lo(&impl.lo[static_cast<size_t>(node) * kBoxDims]);
  Eigen::Map<const Box> hi(&impl.hi[static_cast<size_t>(node) * kBoxDims]);
  Box t = (lo - q).max(0.0f) + (q - hi).max(0.0f);
  return t.square().sum();
}

struct Query {
  const Impl& impl;
  Box q;
  const float* q27;
  SearchResult best;
  FrameExclusion exclude;

  void accumulate(const float* data, float* acc, int d0, int d1) const {
    for (int d = d0; d < d1; ++d) {
      const float qd = q27[d];
      const float* x = data + d * kLeaf;
      for (int p = 0; p < kLeaf; ++p) {
        float t = x[p] - qd;
        acc[p] += t * t;
      }
    }
  }

  void scan_leaf(int leaf) {
    const float* data = &impl.leaf_data[static_cast<size_t>(leaf) * kDims * kLeaf];
    float acc[kLeaf] = {};
    accumulate(data, acc, 0, kEarlyExitDim);
    // Partial sums only grow: skip the rest of the leaf when no point can still win.
    float lowest = acc[0];
    for (int p = 1; p < kLeaf; ++p) lowest = std::min(lowest, acc[p]);
    if (lowest > best.cost) return;
    accumulate(data, acc, kEarlyExitDim, kDims);
    const int* frames = &impl.leaf_frames[static_cast<size_t>(leaf) * kLeaf];
    for (int p = 0; p < kLeaf; ++p)
      if (frames[p] >= 0 && !exclude.contains(frames[p]) &&
          (acc[p] < best.cost || (acc[p] == best.cost && frames[p] < best.frame)))
        best = {frames[p], acc[p]};
  }

  void visit(int node) {
    const Impl::Node& n = impl.nodes[node];
    if (n.leaf >= 0) {
      scan_leaf(n.leaf);
      return;
    }
    float cl = box_cost(impl, n.left, q), cr = box_cost(impl, n.right, q);
    int first = n.left, second = n.right;
    if (cr < cl) std::swap(first, second), std::swap(cl, cr);
    if (cl <= best.cost) visit(first);
    if (cr <= best.cost) visit(second);
  }
};

}  // namespace

struct SearchIndex::Impl : IndexData {};

SearchIndex::SearchIndex(const Database& db) : db_(&db) {
  search_detail::check_database(db);
  auto impl = std::make_shared<Impl>();
  std::vector<int> ids;
  for (int f = 0; f < db.frames; ++f)
    if (db.searchable[f]) ids.push_back(f);
  impl->count = static_cast<int>(ids.size());
  if (!ids.empty()) {
    Builder b{db, *impl, ids};
    b.build(0, static_cast<int>(ids.size()));
  }
  impl_ = std::move(impl);
}

SearchResult SearchIndex::search(const float* query27) const { return search(query27, SearchResult{}); }

SearchResult SearchIndex::search(const float* query27, SearchResult initial) const {
  return search(query27, initial, FrameExclusion{});
}

SearchResult SearchIndex::search(const float* query27, SearchResult initial, FrameExclusion exclude) const {
  if (!impl_) throw std::logic_error("SearchIndex: not built (default-constructed)");
  search_detail::check_query(query27);
  if (initial.frame >= 0) {
    if (initial.frame >= db_->frames) throw std::invalid_argument("SearchIndex: initial frame out of range");
    if (!std::isfinite(initial.cost)) initial.cost = feature_cost(db_->feature(initial.frame), query27);
  }
  if (impl_->nodes.empty()) return initial;
  Query s{*impl_, Box::Zero(), query27, initial, exclude};
  for (int d = 0; d < kDims; ++d) s.q[d] = query27[d];
  if (box_cost(*impl_, 0, s.q) <= s.best.cost) s.visit(0);
  return s.best;
}

void SearchIndex::search_batch(const float* queries, int n, SearchResult* out, int threads) const {
  if (n < 0) throw std::invalid_argument("SearchIndex::search_batch: negative count");
  if (n > 0 && (!queries || !out)) throw std::invalid_argument("SearchIndex::search_batch: null array");
  auto run = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) out[i] = search(queries + static_cast<size_t>(i) * kDims);
  };
#ifdef __EMSCRIPTEN__
  threads = 1;
#endif
  threads = std::max(1, std::min(threads, n / 8));  // a thread per handful of queries at least
  if (threads == 1) return run(0, n);
  // Exceptions (bad queries) are rethrown on the calling thread.
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(threads);
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        run(static_cast<int>(int64_t(n) * t / threads), static_cast<int>(int64_t(n) * (t + 1) / threads));
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

int SearchIndex::size() const { return impl_ ? impl_->count : 0; }

size_t SearchIndex::bytes() const {
  if (!impl_) return 0;
  return impl_->nodes.size() * sizeof(IndexData::Node) + (impl_->lo.size() + impl_->hi.size()) * sizeof(float) +
         impl_->leaf_data.size() * sizeof(float) + impl_->leaf_frames.size() * sizeof(int) + sizeof(Impl);
}

}  // namespace mmrl
