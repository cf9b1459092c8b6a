#include "native/onnx/onnx_policy.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>
#include <onnx/checker.h>
#include <onnx/onnx_pb.h>

#include "native/onnx/weights_checksum.h"
#include "shared/env/env.h"

namespace mmrl::onnx_policy {
namespace {

using Tensor = OnnxPolicy::Tensor;
using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MapC = Eigen::Map<const Mat>;

Tensor read_initializer(const ::onnx::TensorProto& t, const std::string& what) {
  if (t.data_type() != ::onnx::TensorProto::FLOAT)
    throw std::runtime_error(what + ": initializer '" + t.name() + "' is not float");
  for (int64_t d : t.dims())
    if (d < 0 || d > (1 << 24)) throw std::runtime_error(what + ": initializer '" + t.name() + "' has a dimension of " + std::to_string(d));
  Tensor out;
  if (t.dims_size() == 1) out.rows = 1, out.cols = static_cast<int>(t.dims(0));
  else if (t.dims_size() == 2) out.rows = static_cast<int>(t.dims(0)), out.cols = static_cast<int>(t.dims(1));
  else if (t.dims_size() == 0) out.rows = 1, out.cols = 1;
  else throw std::runtime_error(what + ": initializer '" + t.name() + "' has more than 2 dimensions");
  const size_t count = static_cast<size_t>(out.rows) * out.cols;
  if (t.has_raw_data()) {
    if (t.raw_data().size() != count * sizeof(float))
      throw std::runtime_error(what + ": initializer '" + t.name() + "' has the wrong byte size");
    out.data.resize(count);
    std::memcpy(out.data.data(), t.raw_data().data(), count * sizeof(float));
  } else {
    if (static_cast<size_t>(t.float_data_size()) != count)
      throw std::runtime_error(what + ": initializer '" + t.name() + "' has the wrong element count");
    out.data.assign(t.float_data().begin(), t.float_data().end());
  }
  for (float v : out.data)
    if (!std::isfinite(v)) throw std::runtime_error(what + ": initializer '" + t.name() + "' holds NaN/inf");
  return out;
}

int fixed_feature_dim(const ::onnx::ValueInfoProto& v, const std::string& what) {
  const auto& type = v.type();
  if (!type.has_tensor_type() || type.tensor_type().elem_type() != ::onnx::TensorProto::FLOAT)
    throw std::runtime_error(what + ": '" + v.name() + "' is not a float tensor");
  const auto& shape = type.tensor_type().shape();
  if (shape.dim_size() != 2 || !shape.dim(1).has_dim_value())
    throw std::runtime_error(what + ": '" + v.name() + "' is not [N, k]");
  const int64_t k = shape.dim(1).dim_value();
  if (k < 1 || k > 65536) throw std::runtime_error(what + ": '" + v.name() + "' has " + std::to_string(k) + " features (1..65536)");
  return static_cast<int>(k);
}

// Elementwise op with row / scalar broadcasting of b onto a (or a onto b).
template <class F>
Tensor binary(const Tensor& a, const Tensor& b, F f, const std::string& op) {
  auto broadcast_ok = [](const Tensor& big, const Tensor& small) {
    return (small.rows == big.rows || small.rows == 1) && (small.cols == big.cols || small.cols == 1);
  };
  const bool a_big = a.rows * a.cols >= b.rows * b.cols;
  const Tensor& big = a_big ? a : b;
  const Tensor& small = a_big ? b : a;
  if (!broadcast_ok(big, small))
    throw std::runtime_error(op + ": shapes [" + std::to_string(a.rows) + "," + std::to_string(a.cols) + "] and [" +
                             std::to_string(b.rows) + "," + std::to_string(b.cols) + "] do not broadcast");
  Tensor out{big.rows, big.cols, std::vector<float>(big.data.size())};
  for (int r = 0; r < big.rows; ++r)
    for (int c = 0; c < big.cols; ++c) {
      const float x = big.data[static_cast<size_t>(r) * big.cols + c];
      const float y = small.data[static_cast<size_t>(small.rows == 1 ? 0 : r) * small.cols + (small.cols == 1 ? 0 : c)];
      out.data[static_cast<size_t>(r) * big.cols + c] = a_big ? f(x, y) : f(y, x);
    }
  return out;
}

Tensor matmul(const Tensor& a, bool ta, const Tensor& b, bool tb, const std::string& op) {
  const MapC A(a.data.data(), a.rows, a.cols), B(b.data.data(), b.rows, b.cols);
  const int k_a = ta ? a.rows : a.cols, k_b = tb ? b.cols : b.rows;
  if (k_a != k_b) throw std::runtime_error(op + ": inner dimensions differ (" + std::to_string(k_a) + " vs " + std::to_string(k_b) + ")");
  Mat y;
  if (ta && tb) y = A.transpose() * B.transpose();
  else if (ta) y = A.transpose() * B;
  else if (tb) y = A * B.transpose();
  else y = A * B;
  Tensor out{static_cast<int>(y.rows()), static_cast<int>(y.cols()), {}};
  out.data.assign(y.data(), y.data() + y.size());
  return out;
}

const std::string& prop(const std::map<std::string, std::string>& props, const std::string& key, const std::string& what) {
  auto it = props.find(key);
  if (it == props.end()) throw std::runtime_error(what + ": missing metadata '" + key + "' (not an mmrl policy?)");
  return it->second;
}

}  // namespace

OnnxPolicy OnnxPolicy::load(const std::string& path, bool require_checksum) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open policy " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return from_bytes(ss.str(), path, require_checksum);
}

OnnxPolicy OnnxPolicy::from_bytes(const std::string& bytes, const std::string& what, bool require_checksum) {
  ::onnx::ModelProto model;
  if (bytes.empty() || !model.ParseFromString(bytes))
    throw std::runtime_error(what + ": not a valid ONNX file (protobuf parse failed)");
  // Damaged weights are often still a valid model: only the checksum tells them apart.
  if (require_checksum || !stored_weights_checksum(bytes).empty()) verify_weights_checksum(bytes, what);
  try {
    ::onnx::checker::check_model(model);
  } catch (const std::exception& e) {
    throw std::runtime_error(what + ": fails the ONNX checker: " + e.what());
  }
  OnnxPolicy p;
  p.what_ = what;
  const auto& g = model.graph();
  for (const auto& init : g.initializer())
    p.initializers_[init.name()] = std::make_shared<const Tensor>(read_initializer(init, what));
  std::vector<const ::onnx::ValueInfoProto*> inputs;
  for (const auto& v : g.input())
    if (!p.initializers_.count(v.name())) inputs.push_back(&v);  // older exporters list initializers as inputs
  if (inputs.size() != 1 || g.output_size() != 1)
    throw std::runtime_error(what + ": expected one input (obs) and one output (action)");
  p.input_ = inputs[0]->name();
  p.output_ = g.output(0).name();
  p.obs_size_ = fixed_feature_dim(*inputs[0], what);
  p.action_size_ = fixed_feature_dim(g.output(0), what);

  for (const auto& n : g.node()) {
    Node node;
    node.op = n.op_type();
    if (!n.domain().empty()) throw std::runtime_error(what + ": op domain '" + n.domain() + "' unsupported");
    static const char* kOps[] = {"Gemm", "MatMul", "Add", "Sub", "Mul", "Div", "Tanh", "Relu", "Clip"};
    bool known = false;
    for (const char* k : kOps) known = known || node.op == k;
    if (!known) throw std::runtime_error(what + ": unsupported op '" + node.op + "'");
    node.inputs.assign(n.input().begin(), n.input().end());
    node.outputs.assign(n.output().begin(), n.output().end());
    for (const auto& a : n.attribute()) {
      if (a.name() == "alpha") node.alpha = a.f();
      else if (a.name() == "beta") node.beta = a.f();
      else if (a.name() == "transA") node.trans_a = a.i() != 0;
      else if (a.name() == "transB") node.trans_b = a.i() != 0;
      else throw std::runtime_error(what + ": " + node.op + " attribute '" + a.name() + "' unsupported");
    }
    const bool ranged = node.op == "Gemm" || node.op == "Clip";  // optional trailing inputs
    const size_t want = node.op == "Tanh" || node.op == "Relu" ? 1 : ranged ? 0 : 2;
    if ((want && node.inputs.size() != want) || (node.op == "Gemm" && (node.inputs.size() < 2 || node.inputs.size() > 3)) ||
        (node.op == "Clip" && (node.inputs.empty() || node.inputs.size() > 3)) || node.outputs.size() != 1)
      throw std::runtime_error(what + ": " + node.op + " node has the wrong number of inputs/outputs");
    p.nodes_.push_back(std::move(node));
  }

  for (const auto& kv : model.metadata_props()) p.props_[kv.key()] = kv.value();
  p.meta_.env = prop(p.props_, "env", what);
  p.meta_.observation_layout_json = prop(p.props_, "observation_layout", what);
  p.meta_.action_layout_json = prop(p.props_, "action_layout", what);
  const std::string& id = prop(p.props_, "database_id", what);
  try {
    size_t used = 0;
    p.meta_.database_id = std::stoull(id, &used, 16);
    if (used != id.size()) throw std::invalid_argument(id);
    p.meta_.training_steps = std::stoll(prop(p.props_, "training_steps", what));
    p.meta_.seed = std::stoull(prop(p.props_, "seed", what));
  } catch (const std::logic_error&) {
    throw std::runtime_error(what + ": malformed metadata (database_id / training_steps / seed)");
  }
  auto cl = p.props_.find("command_line");
  if (cl != p.props_.end()) p.meta_.command_line = cl->second;

  // A dry run proves the graph is complete and yields [N, action_size].
  std::vector<float> probe(p.obs_size_, 0.0f), out(p.action_size_);
  p.run(probe.data(), 1, out.data());
  return p;
}

void OnnxPolicy::run(const float* obs, int n, float* actions) const {
  std::map<std::string, std::shared_ptr<const Tensor>> values = initializers_;
  auto x = std::make_shared<Tensor>();
  x->rows = n, x->cols = obs_size_;
  x->data.assign(obs, obs + static_cast<size_t>(n) * obs_size_);
  values[input_] = x;
  auto get = [&](const std::string& name) -> const Tensor& {
    auto it = values.find(name);
    if (it == values.end()) throw std::runtime_error(what_ + ": graph uses '" + name + "' before it is computed");
    return *it->second;
  };
  for (const Node& node : nodes_) {
    Tensor y;
    const std::string& op = node.op;
    if (op == "Gemm") {
      y = matmul(get(node.inputs[0]), node.trans_a, get(node.inputs[1]), node.trans_b, what_ + ": Gemm");
      if (node.alpha != 1.0f) for (float& v : y.data) v *= node.alpha;
      if (node.inputs.size() == 3 && !node.inputs[2].empty()) {
        Tensor c = get(node.inputs[2]);
        for (float& v : c.data) v *= node.beta;
        y = binary(y, c, [](float a, float b) { return a + b; }, what_ + ": Gemm bias");
        if (y.rows != n) throw std::runtime_error(what_ + ": Gemm bias changes the batch size");
      }
    } else if (op == "MatMul") {
      y = matmul(get(node.inputs[0]), false, get(node.inputs[1]), false, what_ + ": MatMul");
    } else if (op == "Add") {
      y = binary(get(node.inputs[0]), get(node.inputs[1]), [](float a, float b) { return a + b; }, what_ + ": Add");
    } else if (op == "Sub") {
      y = binary(get(node.inputs[0]), get(node.inputs[1]), [](float a, float b) { return a - b; }, what_ + ": Sub");
    } else if (op == "Mul") {
      y = binary(get(node.inputs[0]), get(node.inputs[1]), [](float a, float b) { return a * b; }, what_ + ": Mul");
    } else if (op == "Div") {
      y = binary(get(node.inputs[0]), get(node.inputs[1]), [](float a, float b) { return a / b; }, what_ + ": Div");
    } else if (op == "Clip") {
      y = get(node.inputs[0]);
      auto bound = [&](size_t i, float fallback) {
        if (node.inputs.size() <= i || node.inputs[i].empty()) return fallback;
        const Tensor& b = get(node.inputs[i]);
        if (b.data.size() != 1) throw std::runtime_error(what_ + ": Clip bounds must be scalars");
        return b.data[0];
      };
      const float lo = bound(1, -INFINITY), hi = bound(2, INFINITY);
      for (float& v : y.data) v = std::min(hi, std::max(lo, v));
    } else if (op == "Tanh") {
      y = get(node.inputs[0]);
      for (float& v : y.data) v = std::tanh(v);
    } else {  // Relu
      y = get(node.inputs[0]);
      for (float& v : y.data) v = v > 0.0f ? v : 0.0f;
    }
    values[node.outputs[0]] = std::make_shared<const Tensor>(std::move(y));
  }
  const Tensor& out = get(output_);
  if (out.rows != n || out.cols != action_size_)
    throw std::runtime_error(what_ + ": graph gives [" + std::to_string(out.rows) + "," + std::to_string(out.cols) +
                             "], expected [N," + std::to_string(action_size_) + "]");
  std::copy(out.data.begin(), out.data.end(), actions);
}

void OnnxPolicy::check_compatible(const std::string& env, const std::string& observation_layout_json,
                                  uint64_t database_id) const {
  if (meta_.env != env)
    throw std::runtime_error(what_ + ": policy was trained for env '" + meta_.env + "', not '" + env + "'");
  if (action_size_ != ActionLayout::kSize || meta_.action_layout_json != ActionLayout::to_json())
    throw std::runtime_error(what_ + ": action layout differs from this build's");
  if (meta_.observation_layout_json != observation_layout_json)
    throw std::runtime_error(what_ + ": observation layout differs from the env's (policy: " +
                             meta_.observation_layout_json + ")");
  if (obs_size_ <= 0) throw std::runtime_error(what_ + ": no observation size");
  if (meta_.database_id != database_id) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%016llx vs %016llx", static_cast<unsigned long long>(meta_.database_id),
                  static_cast<unsigned long long>(database_id));
    throw std::runtime_error(what_ + ": database id differs (policy vs database: " + std::string(buf) + ")");
  }
}

}  // namespace mmrl::onnx_policy
