#include "native/onnx/weights_checksum.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "shared/db/binary_io.h"

namespace mmrl::onnx_policy {
namespace {

// One top-level protobuf field: number, wire type and, for length-delimited ones, the payload.
struct Field {
  uint64_t number = 0;
  int wire = 0;
  size_t begin = 0, end = 0;  // payload bytes (wire type 2)
};

[[noreturn]] void malformed(const std::string& why) { throw std::runtime_error("not a valid ONNX file (" + why + ")"); }

uint64_t varint(std::string_view b, size_t& i) {
  uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (i >= b.size()) malformed("truncated varint");
    const uint8_t c = static_cast<uint8_t>(b[i++]);
    v |= static_cast<uint64_t>(c & 0x7f) << shift;
    if (!(c & 0x80)) return v;
  }
  malformed("varint longer than 10 bytes");
}

std::vector<Field> fields(std::string_view b) {
  std::vector<Field> out;
  size_t i = 0;
  while (i < b.size()) {
    Field f;
    const uint64_t tag = varint(b, i);
    f.number = tag >> 3;
    f.wire = static_cast<int>(tag & 7);
    if (f.number == 0) malformed("field number 0");
    if (f.wire == 0) {
      varint(b, i);
    } else if (f.wire == 1 || f.wire == 5) {
      const size_t n = f.wire == 1 ? 8 : 4;
      if (b.size() - i < n) malformed("truncated fixed-size field");
      i += n;
    } else if (f.wire == 2) {
      const uint64_t n = varint(b, i);
      if (n > b.size() - i) malformed("a field runs past the end of the file");
      f.begin = i;
      f.end = i + static_cast<size_t>(n);
      i = f.end;
    } else {
      malformed("wire type " + std::to_string(f.wire));
    }
    out.push_back(f);
  }
  return out;
}

void put_varint(std::string& s, uint64_t v) {
  while (v >= 0x80) {
    s += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  s += static_cast<char>(v);
}

void put_string_field(std::string& s, int number, std::string_view text) {
  put_varint(s, static_cast<uint64_t>(number) << 3 | 2);
  put_varint(s, text.size());
  s.append(text);
}

constexpr uint64_t kGraphField = 7, kMetadataField = 14, kKeyField = 1, kValueField = 2;

}  // namespace

std::string graph_checksum(std::string_view model_bytes) {
  const Field* graph = nullptr;
  const std::vector<Field> all = fields(model_bytes);
  for (const Field& f : all)
    if (f.number == kGraphField) {
      if (f.wire != 2 || graph) malformed(graph ? "more than one graph" : "graph is not a message");
      graph = &f;
    }
  if (!graph) malformed("no graph");
  const uint64_t h = binary::fnv1a64(reinterpret_cast<const uint8_t*>(model_bytes.data()) + graph->begin,
                                     graph->end - graph->begin);
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string stored_weights_checksum(std::string_view model_bytes) {
  std::string value;
  int found = 0;
  for (const Field& f : fields(model_bytes)) {
    if (f.number != kMetadataField || f.wire != 2) continue;
    const std::string_view entry = model_bytes.substr(f.begin, f.end - f.begin);
    std::string_view key, val;
    for (const Field& e : fields(entry)) {
      if (e.wire != 2) continue;
      if (e.number == kKeyField) key = entry.substr(e.begin, e.end - e.begin);
      if (e.number == kValueField) val = entry.substr(e.begin, e.end - e.begin);
    }
    if (key == kWeightsChecksumKey) {
      ++found;
      value = std::string(val);
    }
  }
  if (found > 1) throw std::runtime_error(std::string("the metadata holds ") + kWeightsChecksumKey + " " +
                                          std::to_string(found) + " times");
  return value;
}

std::string stamp_weights_checksum(std::string model_bytes) {
  if (!stored_weights_checksum(model_bytes).empty())
    throw std::runtime_error(std::string("the file already holds a ") + kWeightsChecksumKey);
  std::string entry;
  put_string_field(entry, kKeyField, kWeightsChecksumKey);
  put_string_field(entry, kValueField, graph_checksum(model_bytes));
  put_string_field(model_bytes, kMetadataField, entry);
  return model_bytes;
}

void verify_weights_checksum(std::string_view model_bytes, const std::string& what) {
  std::string stored, actual;
  try {
    stored = stored_weights_checksum(model_bytes);
    actual = graph_checksum(model_bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error(what + ": " + e.what());
  }
  if (stored.empty())
    throw std::runtime_error(what + ": no " + kWeightsChecksumKey +
                             " in the metadata (exported before checksums?): re-export it with "
                             "`mmrl export --from " + what + " --out NEW.onnx`");
  if (stored != actual)
    throw std::runtime_error(what + ": the weights do not match their checksum (the file is damaged): stored " +
                             stored + ", computed " + actual);
}

}  // namespace mmrl::onnx_policy
