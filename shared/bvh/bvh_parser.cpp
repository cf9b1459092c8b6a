#include "shared/bvh/bvh_parser.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mmrl {

const char* bvh_channel_name(BvhChannel c) {
  switch (c) {
    case BvhChannel::Xposition: return "Xposition";
    case BvhChannel::Yposition: return "Yposition";
    case BvhChannel::Zposition: return "Zposition";
    case BvhChannel::Xrotation: return "Xrotation";
    case BvhChannel::Yrotation: return "Yrotation";
    case BvhChannel::Zrotation: return "Zrotation";
    case BvhChannel::Xscale: return "Xscale";
    case BvhChannel::Yscale: return "Yscale";
    case BvhChannel::Zscale: return "Zscale";
  }
  return "?";
}

namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

bool channel_from_name(std::string_view s, BvhChannel* out) {
  static const BvhChannel all[] = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition,
                                   BvhChannel::Xrotation, BvhChannel::Yrotation, BvhChannel::Zrotation,
                                   BvhChannel::Xscale,    BvhChannel::Yscale,    BvhChannel::Zscale};
  for (BvhChannel c : all)
    if (iequals(s, bvh_channel_name(c))) {
      *out = c;
      return true;
    }
  return false;
}

struct Token {
  std::string_view text;  // empty at end of file
  int line = 0;
  bool eof() const { return text.empty(); }
};

// Whitespace-separated tokens with line numbers; braces are tokens of their own even when glued to a word.
class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
  }

  Token next() {
    skip_space(true);
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    size_t start = pos_;
    if (text_[pos_] == '{' || text_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' && text_[pos_] != '}') ++pos_;
    }
    t.text = text_.substr(start, pos_ - start);
    return t;
  }

  size_t remaining_bytes() const { return text_.size() - pos_; }

  Token peek() {
    size_t p = pos_;
    int l = line_;
    Token t = next();
    pos_ = p;
    line_ = l;
    return t;
  }

  // Rest of the current line, trimmed, stopping before a '{' (joint names may contain spaces: "Bip01 L Thigh").
  Token rest_of_line() {
    skip_space(false);
    Token t;
    t.line = line_;
    size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '{') ++pos_;
    size_t end = pos_;
    while (end > start && is_space(text_[end - 1])) --end;
    t.text = text_.substr(start, end - start);
    return t;
  }

  [[noreturn]] void fail(int line, const std::string& expected, const Token& found) const {
    fail(line, expected, found.eof() ? std::string("end of file") : "'" + printable(found.text) + "'");
  }
  // Binary junk or a whole data line must not flood the message.
  static std::string printable(std::string_view s) {
    std::string out;
    for (size_t i = 0; i < s.size() && i < 40; ++i) {
      unsigned char c = static_cast<unsigned char>(s[i]);
      if (c >= 32 && c < 127) {
        out += static_cast<char>(c);
      } else {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02X", c);
        out += buf;
      }
    }
    if (s.size() > 40) out += "...";
    return out;
  }
  [[noreturn]] void fail(int line, const std::string& expected, const std::string& found) const {
    std::ostringstream os;
    os << source_ << ":" << line << ": expected " << expected << ", found " << found;
    throw BvhError(os.str());
  }

  Token expect(std::string_view word, const std::string& context) {
    Token t = next();
    if (!iequals(t.text, word)) fail(t.line, "'" + std::string(word) + "' " + context, t);
    return t;
  }

  double number(const std::string& what) {
    Token t = next();
    double v = 0.0;
    if (!parse_double(t.text, &v)) fail(t.line, what, t);
    if (!std::isfinite(v)) fail(t.line, "a finite number for " + what, t);
    return v;
  }

  long integer(const std::string& what) {
    Token t = next();
    long v = 0;
    if (!parse_long(t.text, &v)) fail(t.line, what, t);
    return v;
  }

  static bool parse_double(std::string_view s, double* out) {
    if (s.empty() || s.size() > 63) return false;
    char buf[64];
    s.copy(buf, s.size());
    buf[s.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    *out = std::strtod(buf, &end);
    if (end != buf + s.size()) return false;
    return true;  // inf/nan are recognised here and rejected by the caller with a specific message
  }

  static bool parse_long(std::string_view s, long* out) {
    if (s.empty() || s.size() > 20) return false;
    char buf[32];
    s.copy(buf, s.size());
    buf[s.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    *out = std::strtol(buf, &end, 10);
    return end == buf + s.size() && errno == 0;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
  void skip_space(bool newlines) {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') {
        if (!newlines) return;
        ++line_;
      }
      ++pos_;
    }
  }

  std::string_view text_;
  std::string source_;
  size_t pos_ = 0;
  int line_ = 1;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : lex_(text, source) {}

  BvhDocument run() {
    lex_.expect("HIERARCHY", "at the start of a BVH file");
    Token t = lex_.next();
    if (!iequals(t.text, "ROOT")) lex_.fail(t.line, "'ROOT' after HIERARCHY", t);
    for (;;) {
      joint(-1, "ROOT");
      t = lex_.next();
      if (iequals(t.text, "ROOT")) continue;
      if (iequals(t.text, "MOTION")) break;
      lex_.fail(t.line, "'MOTION' after the hierarchy", t);
    }
    motion();
    return std::move(doc_);
  }

 private:
  void offset(BvhJoint& j) {
    lex_.expect("OFFSET", "after '{' of '" + j.name + "'");
    for (int k = 0; k < 3; ++k) j.offset[k] = lex_.number("3 OFFSET numbers of '" + j.name + "'");
  }

  void channels(BvhJoint& j) {
    Token t = lex_.next();
    if (!iequals(t.text, "CHANNELS")) lex_.fail(t.line, "'CHANNELS' after OFFSET of '" + j.name + "'", t);
    Token n = lex_.next();
    long count = 0;
    if (!Lexer::parse_long(n.text, &count) || count < 0 || count > 64)
      lex_.fail(n.line, "a channel count (0..64) after CHANNELS of '" + j.name + "'", n);
    for (long i = 0; i < count; ++i) {
      Token c = lex_.next();
      BvhChannel ch;
      if (!channel_from_name(c.text, &ch)) {
        std::ostringstream what;
        what << count << " channel names (Xposition..Zrotation) for '" << j.name << "', channel " << (i + 1);
        lex_.fail(c.line, what.str(), c);
      }
      j.channels.push_back(ch);
    }
    j.channel_offset = doc_.channel_count;
    doc_.channel_count += static_cast<int>(count);
  }

  void joint(int parent, const char* keyword) {
    Token name = lex_.rest_of_line();
    if (name.text.empty())
      lex_.fail(name.line, std::string("a joint name after ") + keyword, std::string("nothing"));
    BvhJoint j;
    j.name = std::string(name.text);
    j.parent = parent;
    Token b = lex_.next();
    if (b.text != "{") lex_.fail(b.line, std::string("'{' after ") + keyword + " name", b);
    offset(j);
    channels(j);
    const int index = static_cast<int>(doc_.joints.size());
    const std::string jname = j.name;
    doc_.joints.push_back(std::move(j));
    for (;;) {
      Token t = lex_.next();
      if (t.text == "}") return;
      if (iequals(t.text, "JOINT")) {
        joint(index, "JOINT");
      } else if (iequals(t.text, "End")) {
        end_site(index, t);
      } else {
        lex_.fail(t.line, "JOINT, End Site or '}' closing '" + jname + "'", t);
      }
    }
  }

  void end_site(int parent, const Token& end) {
    Token site = lex_.next();
    if (!iequals(site.text, "Site")) lex_.fail(site.line, "'Site' after 'End'", site);
    BvhJoint j;
    j.name = doc_.joints[parent].name + "_End";
    j.parent = parent;
    j.end_site = true;
    j.channel_offset = doc_.channel_count;
    Token b = lex_.next();
    if (b.text != "{") lex_.fail(b.line, "'{' after End Site", b);
    offset(j);
    Token c = lex_.next();
    if (c.text != "}") lex_.fail(c.line, "'}' closing the End Site opened on line " + std::to_string(end.line), c);
    doc_.joints.push_back(std::move(j));
  }

  void motion() {
    Token t = lex_.next();
    if (iequals(t.text, "Frames")) {
      lex_.expect(":", "after 'Frames'");
    } else if (!iequals(t.text, "Frames:")) {
      lex_.fail(t.line, "'Frames:' after MOTION", t);
    }
    Token n = lex_.peek();
    long frames = lex_.integer("a frame count after 'Frames:'");
    if (frames < 0 || frames > 100000000) lex_.fail(n.line, "a frame count of 0..100000000", n);
    lex_.expect("Frame", "after the frame count");
    t = lex_.next();
    if (iequals(t.text, "Time")) {
      lex_.expect(":", "after 'Frame Time'");
    } else if (!iequals(t.text, "Time:")) {
      lex_.fail(t.line, "'Time:' after 'Frame'", t);
    }
    Token ft = lex_.peek();
    double frame_time = lex_.number("a frame time after 'Frame Time:'");
    if (!(frame_time > 0.0)) lex_.fail(ft.line, "a positive frame time", ft);
    if (frame_time < kMinFrameTime || frame_time > kMaxFrameTime)
      lex_.fail(ft.line, "a frame time of 0.0001..1 s (10000..1 frames per second)", ft);
    doc_.frames = static_cast<int>(frames);
    doc_.frame_time = frame_time;

    const size_t total = static_cast<size_t>(frames) * static_cast<size_t>(doc_.channel_count);
    const int C = doc_.channel_count;
    // Every number takes at least two bytes ("0 "): memory grows with what the file holds, never with
    // what its header announces.
    doc_.data.reserve(std::min(total, lex_.remaining_bytes() / 2 + 1));
    for (size_t i = 0; i < total; ++i) {
      Token v = lex_.next();
      const size_t f = i / C, c = i % C;
      if (v.eof()) {
        std::ostringstream what;
        what << frames << " frames x " << C << " channels = " << total << " numbers";
        lex_.fail(v.line, what.str(), "only " + std::to_string(i) + " (file ends in frame " + std::to_string(f) + ")");
      }
      double x = 0.0;
      if (!Lexer::parse_double(v.text, &x)) {
        std::ostringstream what;
        what << "a number (frame " << f << ", channel " << c << ")";
        lex_.fail(v.line, what.str(), v);
      }
      if (!std::isfinite(x)) {
        std::ostringstream what;
        what << "a finite number (frame " << f << ", channel " << c << ")";
        lex_.fail(v.line, what.str(), v);
      }
      doc_.data.push_back(x);
    }
    Token extra = lex_.next();
    if (!extra.eof()) {
      std::ostringstream what;
      what << "end of file after " << frames << " frames x " << C << " channels";
      lex_.fail(extra.line, what.str(), extra);
    }
  }

  Lexer lex_;
  BvhDocument doc_;
};

}  // namespace

BvhDocument parse_bvh(std::string_view text, const std::string& source_name) {
  return Parser(text, source_name).run();
}

BvhDocument load_bvh_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BvhError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_bvh(ss.str(), path);
}

}  // namespace mmrl
