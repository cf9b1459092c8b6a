#include "native/onnx/onnx_export.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <onnx/checker.h>
#include <onnx/onnx_pb.h>

#include "native/onnx/onnx_policy.h"
#include "native/onnx/weights_checksum.h"
#include "shared/io/atomic_file.h"

namespace mmrl::onnx_policy {
namespace {

void add_initializer(::onnx::GraphProto& g, const std::string& name, std::vector<int64_t> dims,
                     const std::vector<float>& data) {
  ::onnx::TensorProto* t = g.add_initializer();
  t->set_name(name);
  t->set_data_type(::onnx::TensorProto::FLOAT);
  for (int64_t d : dims) t->add_dims(d);
  t->set_raw_data(std::string(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(float)));
}

void add_int_initializer(::onnx::GraphProto& g, const std::string& name, const std::vector<int64_t>& data) {
  ::onnx::TensorProto* t = g.add_initializer();
  t->set_name(name);
  t->set_data_type(::onnx::TensorProto::INT64);
  t->add_dims(static_cast<int64_t>(data.size()));
  for (int64_t v : data) t->add_int64_data(v);
}

void add_value_info(::onnx::ValueInfoProto* v, const std::string& name, int size) {
  v->set_name(name);
  auto* tensor = v->mutable_type()->mutable_tensor_type();
  tensor->set_elem_type(::onnx::TensorProto::FLOAT);
  auto* shape = tensor->mutable_shape();
  shape->add_dim()->set_dim_param("N");  // dynamic batch
  shape->add_dim()->set_dim_value(size);
}

::onnx::NodeProto* add_node(::onnx::GraphProto& g, const std::string& op, std::vector<std::string> inputs,
                            const std::string& output) {
  ::onnx::NodeProto* n = g.add_node();
  n->set_op_type(op);
  n->set_name(output + "_" + op);
  for (const auto& in : inputs) n->add_input(in);
  n->add_output(output);
  return n;
}

void add_ints_attribute(::onnx::NodeProto* n, const std::string& name, const std::vector<int64_t>& values) {
  auto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(::onnx::AttributeProto::INTS);
  for (int64_t v : values) a->add_ints(v);
}

void add_int_attribute(::onnx::NodeProto* n, const std::string& name, int64_t value) {
  auto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(::onnx::AttributeProto::INT);
  a->set_i(value);
}

// Columns [begin, end) of a [N, k] tensor.
void add_column_slice(::onnx::GraphProto& g, const std::string& input, int begin, int end, const std::string& y) {
  add_int_initializer(g, y + ".starts", {begin});
  add_int_initializer(g, y + ".ends", {end});
  add_int_initializer(g, y + ".axes", {1});
  add_node(g, "Slice", {input, y + ".starts", y + ".ends", y + ".axes"}, y);
}

void check_grid(const GridReading& grid, int obs_size) {
  if (grid.convs.empty()) return;
  if (grid.planes <= 0 || grid.cells <= 0 || grid.begin < 0 || grid.begin + grid.size() > obs_size)
    throw std::invalid_argument("export: the sensor grid does not fit the observation");
  int channels = grid.planes, side = grid.cells;
  for (const ConvLayer& c : grid.convs) {
    side -= c.kernel - 1;
    if (c.in != channels || c.kernel < 1 || side < 1 || c.out < 1 ||
        c.weight.size() != static_cast<size_t>(c.out) * c.in * c.kernel * c.kernel || c.bias.size() != static_cast<size_t>(c.out))
      throw std::invalid_argument("export: convolution shapes do not chain");
    channels = c.out;
  }
}

void add_meta(::onnx::ModelProto& m, const std::string& key, const std::string& value) {
  auto* p = m.add_metadata_props();
  p->set_key(key);
  p->set_value(value);
}

}  // namespace

std::string database_id_hex(uint64_t id) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
  return buf;
}

void build_model(const PolicyWeights& w, ::onnx::ModelProto& model) {
  const int d = w.observation_size();
  if (d <= 0 || w.obs_std.size() != w.obs_mean.size()) throw std::invalid_argument("export: bad observation normalization");
  if (w.layers.empty()) throw std::invalid_argument("export: policy has no layers");
  if (w.activation != "tanh" && w.activation != "relu") throw std::invalid_argument("export: unknown activation " + w.activation);
  check_grid(w.grid, d);
  int in = w.grid.dense_input_size(d);
  for (const DenseLayer& l : w.layers) {
    if (l.in != in || l.weight.size() != static_cast<size_t>(l.in) * l.out || l.bias.size() != static_cast<size_t>(l.out))
      throw std::invalid_argument("export: layer shapes do not chain");
    in = l.out;
  }

  model.Clear();
  model.set_ir_version(kIrVersion);
  model.set_producer_name("mmrl");
  model.set_producer_version("0.1");
  model.set_model_version(1);
  auto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOpset);

  ::onnx::GraphProto& g = *model.mutable_graph();
  g.set_name("mmrl_policy");
  add_value_info(g.add_input(), "obs", d);
  add_value_info(g.add_output(), "action", w.action_size());

  // Observation normalization lives in the graph, so the page feeds raw observations.
  add_initializer(g, "obs_mean", {d}, w.obs_mean);
  add_initializer(g, "obs_std", {d}, w.obs_std);
  add_node(g, "Sub", {"obs", "obs_mean"}, "obs_centered");
  add_node(g, "Div", {"obs_centered", "obs_std"}, "obs_scaled");
  std::string x = "obs_scaled";
  if (w.obs_clip > 0) {
    add_initializer(g, "obs_clip_min", {}, {-w.obs_clip});
    add_initializer(g, "obs_clip_max", {}, {w.obs_clip});
    add_node(g, "Clip", {"obs_scaled", "obs_clip_min", "obs_clip_max"}, "obs_normalized");
    x = "obs_normalized";
  }
  const std::string act = w.activation == "tanh" ? "Tanh" : "Relu";
  if (!w.grid.convs.empty()) {
    // As ppo::GridEncoder: the sensor's values as an image, convolved, flattened, then concatenated
    // with the observation's other values.
    const GridReading& grid = w.grid;
    const int end = grid.begin + grid.size();
    add_column_slice(g, x, grid.begin, end, "grid.values");
    add_int_initializer(g, "grid.image_shape", {-1, grid.planes, grid.cells, grid.cells});
    add_node(g, "Reshape", {"grid.values", "grid.image_shape"}, "grid.image");
    std::string image = "grid.image";
    for (size_t i = 0; i < grid.convs.size(); ++i) {
      const ConvLayer& c = grid.convs[i];
      const std::string p = "conv" + std::to_string(i);
      add_initializer(g, p + ".weight", {c.out, c.in, c.kernel, c.kernel}, c.weight);
      add_initializer(g, p + ".bias", {c.out}, c.bias);
      auto* conv = add_node(g, "Conv", {image, p + ".weight", p + ".bias"}, p + ".conv");
      add_ints_attribute(conv, "kernel_shape", {c.kernel, c.kernel});
      add_node(g, act, {p + ".conv"}, p + ".act");
      image = p + ".act";
    }
    auto* flatten = add_node(g, "Flatten", {image}, "grid.features");
    add_int_attribute(flatten, "axis", 1);
    std::vector<std::string> parts = {"grid.features"};
    if (grid.begin > 0) {
      add_column_slice(g, x, 0, grid.begin, "obs.before_grid");
      parts.push_back("obs.before_grid");
    }
    if (end < d) {
      add_column_slice(g, x, end, d, "obs.after_grid");
      parts.push_back("obs.after_grid");
    }
    auto* concat = add_node(g, "Concat", parts, "dense.input");
    add_int_attribute(concat, "axis", 1);
    x = "dense.input";
  }
  auto dense = [&](const DenseLayer& l, const std::string& p, const std::string& input, const std::string& y) {
    add_initializer(g, p + ".weight", {l.out, l.in}, l.weight);
    add_initializer(g, p + ".bias", {l.out}, l.bias);
    auto* gemm = add_node(g, "Gemm", {input, p + ".weight", p + ".bias"}, y);
    auto* trans_b = gemm->add_attribute();
    trans_b->set_name("transB");
    trans_b->set_type(::onnx::AttributeProto::INT);
    trans_b->set_i(1);  // weights are [out, in], as torch stores them
  };
  for (size_t i = 0; i < w.layers.size(); ++i) {
    const std::string p = "layer" + std::to_string(i);
    const bool last = i + 1 == w.layers.size();
    const std::string y = last ? "action" : p + ".linear";
    dense(w.layers[i], p, x, y);
    if (!last) {
      add_node(g, act, {y}, p + ".act");
      x = p + ".act";
    }
  }

  const PolicyMetadata& m = w.meta;
  add_meta(model, "producer", "mmrl");
  add_meta(model, "env", m.env);
  add_meta(model, "observation_layout", m.observation_layout_json);
  add_meta(model, "action_layout", m.action_layout_json);
  add_meta(model, "database_id", database_id_hex(m.database_id));
  add_meta(model, "training_steps", std::to_string(m.training_steps));
  add_meta(model, "seed", std::to_string(m.seed));
  add_meta(model, "command_line", m.command_line);
  add_meta(model, "activation", w.activation);

  ::onnx::checker::check_model(model);
}

void export_onnx(const PolicyWeights& weights, const std::string& path) {
  ::onnx::ModelProto model;
  build_model(weights, model);
  std::string bytes;
  if (!model.SerializeToString(&bytes)) throw std::runtime_error("export: cannot serialize the model");
  io::write_file_atomic(path, stamp_weights_checksum(std::move(bytes)));
}

void restamp_onnx(const std::string& in_path, const std::string& out_path) {
  std::ifstream in(in_path, std::ios::binary);
  if (!in) throw std::runtime_error("export: cannot open " + in_path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string bytes = ss.str();
  OnnxPolicy::from_bytes(bytes, in_path, false);  // loads, and a checksum already there must match
  if (stored_weights_checksum(bytes).empty()) bytes = stamp_weights_checksum(std::move(bytes));
  io::write_file_atomic(out_path, bytes);
}

}  // namespace mmrl::onnx_policy
