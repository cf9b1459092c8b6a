#pragma once
// Little-endian byte writer/reader for the database file: explicit sizes, no struct dumps,
// so the same bytes load natively and in WASM. The reader throws on any overrun.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace mmrl::binary {

// FNV-1a 64: the file checksum and the database id.
inline uint64_t fnv1a64(const uint8_t* data, size_t size, uint64_t h = 14695981039346656037ull) {
  for (size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}

struct Writer {
  std::vector<uint8_t> bytes;

  void u8(uint8_t v) { bytes.push_back(v); }
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f32(float v) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  void raw(const uint8_t* p, size_t n) { bytes.insert(bytes.end(), p, p + n); }
};

struct Reader {
  const uint8_t* data;
  size_t size;
  size_t pos = 0;
  std::string what;  // names the thing being read, for error messages

  Reader(const uint8_t* d, size_t n, std::string w) : data(d), size(n), what(std::move(w)) {}

  size_t remaining() const { return size - pos; }
  void need(size_t n, const char* field) const {
    if (n > remaining())
      throw std::runtime_error(what + ": truncated while reading " + field + " (need " + std::to_string(n) +
                               " bytes, " + std::to_string(remaining()) + " left)");
  }
  uint8_t u8(const char* field) {
    need(1, field);
    return data[pos++];
  }
  uint32_t u32(const char* field) {
    need(4, field);
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(data[pos + i]) << (8 * i);
    pos += 4;
    return v;
  }
  uint64_t u64(const char* field) {
    need(8, field);
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(data[pos + i]) << (8 * i);
    pos += 8;
    return v;
  }
  int32_t i32(const char* field) { return static_cast<int32_t>(u32(field)); }
  float f32(const char* field) {
    uint32_t u = u32(field);
    float v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  std::string str(const char* field) {
    uint32_t n = u32(field);
    need(n, field);
    std::string s(reinterpret_cast<const char*>(data + pos), n);
    pos += n;
    return s;
  }
};

}  // namespace mmrl::binary
