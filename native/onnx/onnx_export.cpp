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
  int in = d;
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
