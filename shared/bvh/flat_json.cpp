#include "shared/bvh/flat_json.h"

#include <stdexcept>

namespace mmrl {

namespace {

struct JsonReader {
  const std::string& s;
  size_t i = 0;

  [[noreturn]] void fail(const std::string& expected) const {
    std::string found = i < s.size() ? "'" + std::string(1, s[i]) + "'" : std::string("end of text");
    throw std::runtime_error("role map JSON at character " + std::to_string(i + 1) + ": expected " + expected +
                             ", found " + found);
  }
  void ws() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  void expect(char c, const char* what) {
    ws();
    if (i >= s.size() || s[i] != c) fail(what);
    ++i;
  }
  std::string string_value() {
    ws();
    if (i >= s.size() || s[i] != '"') fail("a string in double quotes");
    ++i;
    std::string r;
    while (i < s.size() && s[i] != '"') {
      if (s[i] == '\\') {
        ++i;
        if (i >= s.size()) fail("an escaped character");
        char e = s[i];
        if (e == 'n') r += '\n';
        else if (e == 't') r += '\t';
        else if (e == '"' || e == '\\' || e == '/') r += e;
        else fail("a simple escape (\\\" \\\\ \\/ \\n \\t)");
      } else {
        r += s[i];
      }
      ++i;
    }
    if (i >= s.size()) fail("a closing '\"'");
    ++i;
    return r;
  }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> parse_flat_json_object(const std::string& text) {
  JsonReader r{text};
  std::vector<std::pair<std::string, std::string>> out;
  r.expect('{', "'{'");
  r.ws();
  if (r.i < text.size() && text[r.i] == '}') {
    ++r.i;
  } else {
    for (;;) {
      std::string key = r.string_value();
      r.expect(':', "':' after a key");
      std::string value = r.string_value();
      out.emplace_back(std::move(key), std::move(value));
      r.ws();
      if (r.i < text.size() && text[r.i] == ',') {
        ++r.i;
        continue;
      }
      r.expect('}', "',' or '}'");
      break;
    }
  }
  r.ws();
  if (r.i != text.size()) r.fail("end of text after the object");
  return out;
}

}  // namespace mmrl
