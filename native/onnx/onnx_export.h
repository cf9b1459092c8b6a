#pragma once
// PolicyWeights -> ONNX (opset 13, IR 8): one graph from the raw observation "obs" [N, obs_size]
// to the action mean "action" [N, 12]: Sub(mean) -> Div(std) -> Clip -> Gemm -> act -> Gemm -> act -> Gemm.
// With a grid reading (PolicyWeights::grid) the normalized observation goes first through
// Slice -> Reshape -> (Conv -> act) x k -> Flatten, concatenated with its other columns.
// metadata_props (all strings): observation_layout, action_layout (JSON), env, database_id
// (16 hex digits), training_steps, seed, command_line, activation, producer, and weights_checksum
// (weights_checksum.h), stamped on the serialized file.
#include <string>

#include "native/onnx/policy_weights.h"

namespace onnx { class ModelProto; }

namespace mmrl::onnx_policy {

constexpr int kOpset = 13;
constexpr int kIrVersion = 8;

void build_model(const PolicyWeights& weights, ::onnx::ModelProto& model);  // passes onnx::checker
void export_onnx(const PolicyWeights& weights, const std::string& path);  // atomic write
// An ONNX policy file exported before checksums, re-written with its weights checksum (graph bytes
// unchanged). Refuses a file that does not load, and one whose checksum is present but wrong.
void restamp_onnx(const std::string& in_path, const std::string& out_path);
std::string database_id_hex(uint64_t id);

}  // namespace mmrl::onnx_policy
