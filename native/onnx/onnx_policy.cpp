#include "native/onnx/onnx_policy.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <onnx/checker.h>
#include <onnx/onnx_pb.h>

#include "native/onnx/weights_checksum.h"
#include "shared/env/env.h"

namespace mmrl::onnx_policy {
namespace {

using Tensor = OnnxPolicy::Tensor;

std::vector<int64_t> initializer_dims(const ::onnx::TensorProto& t, const std::string& what) {
  if (t.dims_size() > 4) throw std::runtime_error(what + ": initializer '" + t.name() + "' has more than 4 dimensions");
  std::vector<int64_t> dims;
  for (int64_t d : t.dims()) {
    if (d < 0 || d > (1 << 24)) throw std::runtime_error(what + ": initializer '" + t.name() + "' has a dimension of " + std::to_string(d));
    dims.push_back(d);
  }
  if (Tensor::count(dims) > (1 << 24)) throw std::runtime_error(what + ": initializer '" + t.name() + "' is too large");
  return dims;
}

// The `count` elements of an initializer, from its raw bytes or its typed field (float_data / int64_data).
template <class T, class Field>
std::vector<T> initializer_values(const ::onnx::TensorProto& t, size_t count, const Field& typed, const std::string& what) {
  std::vector<T> out;
  if (t.has_raw_data()) {
    if (t.raw_data().size() != count * sizeof(T))
      throw std::runtime_error(what + ": initializer '" + t.name() + "' has the wrong byte size");
    out.resize(count);
    std::memcpy(out.data(), t.raw_data().data(), count * sizeof(T));
  } else {
    if (static_cast<size_t>(typed.size()) != count)
      throw std::runtime_error(what + ": initializer '" + t.name() + "' has the wrong element count");
    out.assign(typed.begin(), typed.end());
  }
  return out;
}

Tensor read_initializer(const ::onnx::TensorProto& t, const std::string& what) {
  Tensor out;
  out.dims = initializer_dims(t, what);
  out.data = initializer_values<float>(t, static_cast<size_t>(Tensor::count(out.dims)), t.float_data(), what);
  for (float v : out.data)
    if (!std::isfinite(v)) throw std::runtime_error(what + ": initializer '" + t.name() + "' holds NaN/inf");
  return out;
}

std::vector<int64_t> read_int_initializer(const ::onnx::TensorProto& t, const std::string& what) {
  const std::vector<int64_t> dims = initializer_dims(t, what);
  if (dims.size() > 1) throw std::runtime_error(what + ": int64 initializer '" + t.name() + "' is not 1-D");
  return initializer_values<int64_t>(t, static_cast<size_t>(Tensor::count(dims)), t.int64_data(), what);
}

// A Conv attribute the evaluator's conv2d does not do (padding, strides, dilations, groups) is refused.
void check_conv_attribute(const ::onnx::AttributeProto& a, const std::string& what) {
  auto all = [&](int64_t v) {
    for (int64_t x : a.ints())
      if (x != v) return false;
    return true;
  };
  const std::string& n = a.name();
  const bool ok = n == "kernel_shape" || (n == "strides" && all(1)) || (n == "dilations" && all(1)) ||
                  (n == "pads" && all(0)) || (n == "group" && a.i() == 1) ||
                  (n == "auto_pad" && (a.s() == "NOTSET" || a.s() == "VALID"));
  if (!ok) throw std::runtime_error(what + ": Conv attribute '" + n + "' other than stride 1, no padding, one group is unsupported");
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
  for (const auto& init : g.initializer()) {
    if (init.data_type() == ::onnx::TensorProto::INT64)
      p.int_initializers_[init.name()] = read_int_initializer(init, what);
    else if (init.data_type() == ::onnx::TensorProto::FLOAT)
      p.initializers_[init.name()] = std::make_shared<const Tensor>(read_initializer(init, what));
    else
      throw std::runtime_error(what + ": initializer '" + init.name() + "' is neither float nor int64");
  }
  std::vector<const ::onnx::ValueInfoProto*> inputs;
  for (const auto& v : g.input())
    if (!p.initializers_.count(v.name()) && !p.int_initializers_.count(v.name())) inputs.push_back(&v);  // older exporters list initializers as inputs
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
    static const char* kOps[] = {"Gemm", "MatMul", "Add", "Sub", "Mul", "Div", "Tanh", "Relu", "Clip",
                                 "Slice", "Reshape", "Flatten", "Concat", "Conv"};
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
      else if (a.name() == "axis" && (node.op == "Flatten" || node.op == "Concat")) node.axis = a.i(), node.has_axis = true;
      else if (node.op == "Conv") check_conv_attribute(a, what);
      else throw std::runtime_error(what + ": " + node.op + " attribute '" + a.name() + "' unsupported");
    }
    // Inputs allowed per op: [fewest, most].
    const std::string& op = node.op;
    size_t lo = 2, hi = 2;
    if (op == "Tanh" || op == "Relu" || op == "Flatten") lo = hi = 1;
    else if (op == "Gemm" || op == "Conv") lo = 2, hi = 3;
    else if (op == "Clip") lo = 1, hi = 3;
    else if (op == "Slice") lo = 3, hi = 5;
    else if (op == "Concat") lo = 1, hi = 64;
    if (node.inputs.size() < lo || node.inputs.size() > hi || node.outputs.size() != 1)
      throw std::runtime_error(what + ": " + op + " node has the wrong number of inputs/outputs");
    if (op == "Concat" && !node.has_axis) throw std::runtime_error(what + ": Concat node has no axis");
    // Shape arguments must be constants: the evaluator computes float tensors only.
    for (size_t i = 1; (op == "Slice" || op == "Reshape") && i < node.inputs.size(); ++i)
      if ((i <= 2 && node.inputs[i].empty()) || (!node.inputs[i].empty() && !p.int_initializers_.count(node.inputs[i])))
        throw std::runtime_error(what + ": " + op + " input '" + node.inputs[i] + "' is not an int64 initializer");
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
  x->dims = {n, obs_size_};
  x->data.assign(obs, obs + static_cast<size_t>(n) * obs_size_);
  values[input_] = x;
  auto get = [&](const std::string& name) -> const Tensor& {
    auto it = values.find(name);
    if (it == values.end()) throw std::runtime_error(what_ + ": graph uses '" + name + "' before it is computed");
    return *it->second;
  };
  auto ints = [&](const Node& node, size_t i) -> const std::vector<int64_t>* {
    if (node.inputs.size() <= i || node.inputs[i].empty()) return nullptr;
    return &int_initializers_.at(node.inputs[i]);  // the loader checked they are there
  };
  using ops::Binary;
  for (const Node& node : nodes_) {
    Tensor y;
    const std::string& op = node.op;
    const std::string where = what_ + ": " + op + " '" + node.outputs[0] + "'";
    if (op == "Gemm") {
      y = ops::matmul(get(node.inputs[0]), node.trans_a, get(node.inputs[1]), node.trans_b, where);
      if (node.alpha != 1.0f) for (float& v : y.data) v *= node.alpha;
      if (node.inputs.size() == 3 && !node.inputs[2].empty()) {
        Tensor c = get(node.inputs[2]);
        for (float& v : c.data) v *= node.beta;
        y = ops::binary(y, c, Binary::Add, where + " bias");
        if (y.rank() != 2 || y.dims[0] != n) throw std::runtime_error(where + ": the bias changes the batch size");
      }
    } else if (op == "MatMul") {
      y = ops::matmul(get(node.inputs[0]), false, get(node.inputs[1]), false, where);
    } else if (op == "Add" || op == "Sub" || op == "Mul" || op == "Div") {
      const Binary b = op == "Add" ? Binary::Add : op == "Sub" ? Binary::Sub : op == "Mul" ? Binary::Mul : Binary::Div;
      y = ops::binary(get(node.inputs[0]), get(node.inputs[1]), b, where);
    } else if (op == "Clip") {
      y = get(node.inputs[0]);
      auto bound = [&](size_t i, float fallback) {
        if (node.inputs.size() <= i || node.inputs[i].empty()) return fallback;
        const Tensor& b = get(node.inputs[i]);
        if (b.data.size() != 1) throw std::runtime_error(where + ": bounds must be scalars");
        return b.data[0];
      };
      const float lo = bound(1, -INFINITY), hi = bound(2, INFINITY);
      for (float& v : y.data) v = std::min(hi, std::max(lo, v));
    } else if (op == "Tanh") {
      y = get(node.inputs[0]);
      for (float& v : y.data) v = std::tanh(v);
    } else if (op == "Relu") {
      y = get(node.inputs[0]);
      for (float& v : y.data) v = v > 0.0f ? v : 0.0f;
    } else if (op == "Slice") {
      const Tensor& data = get(node.inputs[0]);
      const std::vector<int64_t>& starts = *ints(node, 1);
      const std::vector<int64_t>* axes = ints(node, 3);
      const std::vector<int64_t>* steps = ints(node, 4);
      std::vector<int64_t> all_axes(starts.size());
      for (size_t i = 0; i < all_axes.size(); ++i) all_axes[i] = static_cast<int64_t>(i);
      if (steps)
        for (int64_t s : *steps)
          if (s != 1) throw std::runtime_error(where + ": steps other than 1 are unsupported");
      y = ops::slice(data, starts, *ints(node, 2), axes ? *axes : all_axes, where);
    } else if (op == "Reshape") {
      y = ops::reshape(get(node.inputs[0]), *ints(node, 1), where);
    } else if (op == "Flatten") {
      y = ops::flatten(get(node.inputs[0]), node.axis, where);
    } else if (op == "Concat") {
      std::vector<const Tensor*> parts;
      for (const std::string& in : node.inputs) parts.push_back(&get(in));
      y = ops::concat(parts, node.axis, where);
    } else {  // Conv
      const bool has_bias = node.inputs.size() == 3 && !node.inputs[2].empty();
      y = ops::conv2d(get(node.inputs[0]), get(node.inputs[1]), has_bias ? &get(node.inputs[2]) : nullptr, where);
    }
    values[node.outputs[0]] = std::make_shared<const Tensor>(std::move(y));
  }
  const Tensor& out = get(output_);
  if (out.rank() != 2 || out.dims[0] != n || out.dims[1] != action_size_)
    throw std::runtime_error(what_ + ": graph gives " + ops::shape_text(out.dims) + ", expected [N," +
                             std::to_string(action_size_) + "]");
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
