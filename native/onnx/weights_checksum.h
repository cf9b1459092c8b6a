#pragma once
// The checksum that ties a policy file to its weights: FNV-1a 64 over the bytes of the serialized graph
// (ModelProto field 7: every initializer and the nodes that use them), stored in the model's metadata as
// weights_checksum = "fnv1a64:<16 hex digits>". The exporter stamps it; the native loader and the page
// (web/src/onnx_checksum.js, the same byte scan) refuse a file whose graph does not match it.
#include <string>
#include <string_view>

namespace mmrl::onnx_policy {

inline constexpr const char* kWeightsChecksumKey = "weights_checksum";

// "fnv1a64:..." of the file's graph bytes; throws if the bytes are not a protobuf with exactly one graph.
std::string graph_checksum(std::string_view model_bytes);

// The stored value, "" when there is none; throws if the key appears more than once.
std::string stored_weights_checksum(std::string_view model_bytes);

// The file with its checksum entry appended (a repeated metadata field: the graph's bytes are untouched).
// Throws if the file already holds one.
std::string stamp_weights_checksum(std::string model_bytes);

// Throws std::runtime_error("<what>: ...") when the checksum is missing or differs from the graph's.
void verify_weights_checksum(std::string_view model_bytes, const std::string& what);

}  // namespace mmrl::onnx_policy
