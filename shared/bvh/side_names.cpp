#include "shared/bvh/side_names.h"

#include <cctype>

namespace mmrl {

namespace {

std::string lower(const std::string& s) {
  std::string r = s;
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

std::string alnum(const std::string& s) {
  std::string r;
  for (char c : s)
    if (std::isalnum(static_cast<unsigned char>(c))) r += c;
  return r;
}

bool is_sep(char c) { return c == ' ' || c == '_' || c == '.' || c == '-' || c == ':'; }

// Strips a namespace ("mixamorig:") and a 3dsMax biped prefix ("Bip01 ") - they carry no side.
std::string strip_prefixes(std::string s) {
  size_t colon = s.find_last_of(':');
  if (colon != std::string::npos) s = s.substr(colon + 1);
  std::string l = lower(s);
  if (l.size() > 6 && l.compare(0, 5, "bip01") == 0 && is_sep(l[5])) s = s.substr(6);
  return s;
}

}  // namespace

std::vector<SideReading> side_readings(const std::string& name) {
  std::vector<SideReading> out;
  const std::string s = lower(strip_prefixes(name));
  for (auto [word, side] : {std::pair<const char*, Side>{"left", Side::Left}, {"right", Side::Right}}) {
    size_t at = s.find(word);
    if (at != std::string::npos) out.push_back({side, alnum(s.substr(0, at) + s.substr(at + std::string(word).size()))});
  }
  if (s.size() > 1 && (s[0] == 'l' || s[0] == 'r'))  // lfemur, "L Thigh", l_foot
    out.push_back({s[0] == 'l' ? Side::Left : Side::Right, alnum(s.substr(1))});
  if (s.size() > 2 && (s.back() == 'l' || s.back() == 'r') && is_sep(s[s.size() - 2]))  // thigh_l, foot.r
    out.push_back({s.back() == 'l' ? Side::Left : Side::Right, alnum(s.substr(0, s.size() - 2))});
  out.push_back({Side::None, alnum(s)});
  return out;
}

std::vector<std::string> mirrored_names(const std::string& name) {
  std::vector<std::string> out;
  static const std::pair<const char*, const char*> words[] = {
      {"Left", "Right"}, {"left", "right"}, {"LEFT", "RIGHT"}, {"Right", "Left"}, {"right", "left"}, {"RIGHT", "LEFT"}};
  for (auto [from, to] : words) {
    size_t at = name.find(from);
    if (at != std::string::npos) out.push_back(name.substr(0, at) + to + name.substr(at + std::string(from).size()));
  }
  auto swap_letter = [](char c) -> char {
    switch (c) {
      case 'L': return 'R';
      case 'R': return 'L';
      case 'l': return 'r';
      case 'r': return 'l';
      default: return 0;
    }
  };
  // A single-letter marker between separators ("Bip01 L Thigh", "arm_l_01") or at either end ("lfemur", "thigh_l").
  for (size_t i = 0; i < name.size(); ++i) {
    char m = swap_letter(name[i]);
    if (!m) continue;
    bool sep_before = i == 0 || is_sep(name[i - 1]);
    bool sep_after = i + 1 == name.size() || is_sep(name[i + 1]);
    bool at_start = i == 0 && name.size() > 1;
    if ((sep_before && sep_after && name.size() > 1) || at_start) {
      std::string r = name;
      r[i] = m;
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace mmrl
