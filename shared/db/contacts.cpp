#include "shared/db/contacts.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "shared/bvh/ground.h"

namespace mmrl {

std::vector<float> series_speeds(const std::vector<Vec3>& p, float fps, bool horizontal) {
  const int n = static_cast<int>(p.size());
  std::vector<float> s(n, 0.0f);
  if (n < 2) return s;
  for (int f = 0; f < n; ++f) {
    int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    Vec3 v = (p[b] - p[a]) * (fps / static_cast<float>(b - a));
    if (horizontal) v.y() = 0.0f;
    s[f] = v.norm();
  }
  return s;
}

static std::vector<uint8_t> median_filter(const std::vector<uint8_t>& in, int width) {
  const int n = static_cast<int>(in.size()), r = width / 2;
  if (r <= 0) return in;
  std::vector<uint8_t> out(n);
  for (int f = 0; f < n; ++f) {
    int on = 0, count = 0;
    for (int j = f - r; j <= f + r; ++j) {
      on += in[std::clamp(j, 0, n - 1)];  // 'nearest' at the clip ends
      ++count;
    }
    out[f] = 2 * on > count ? 1 : 0;
  }
  return out;
}

std::vector<std::array<uint8_t, 2>> compute_contacts(const FootPoints& left, const FootPoints& right, float fps,
                                                     float height, float speed, int median_width,
                                                     bool horizontal_speed) {
  if (left.points.empty() || left.points.size() != right.points.size())
    throw std::invalid_argument("compute_contacts: both feet need the same, non-empty set of contact points");
  const int n = static_cast<int>(left.points[0].size());
  const FootPoints* sides[2] = {&left, &right};
  std::array<std::vector<uint8_t>, 2> raw{std::vector<uint8_t>(n, 0), std::vector<uint8_t>(n, 0)};
  for (size_t k = 0; k < left.points.size(); ++k) {
    // Ground level of this kind of point: its lowest height over the clip, either foot, ignoring the few
    // frames that sink below the rest (robust_floor): one bad frame must not lift the ground off the feet.
    std::vector<float> heights;
    heights.reserve(2 * static_cast<size_t>(n));
    for (const FootPoints* s : sides)
      for (const Vec3& p : s->points[k]) heights.push_back(p.y());
    const float ground = robust_floor(std::move(heights));
    for (int side = 0; side < 2; ++side) {
      const auto& p = sides[side]->points[k];
      if (static_cast<int>(p.size()) != n) throw std::invalid_argument("compute_contacts: series lengths differ");
      std::vector<float> v = series_speeds(p, fps, horizontal_speed);
      for (int f = 0; f < n; ++f)
        if (p[f].y() < ground + height && v[f] < speed) raw[side][f] = 1;
    }
  }
  std::vector<std::array<uint8_t, 2>> out(n);
  for (int side = 0; side < 2; ++side) {
    std::vector<uint8_t> m = median_filter(raw[side], median_width);
    for (int f = 0; f < n; ++f) out[f][side] = m[f];
  }
  return out;
}

std::vector<std::array<uint8_t, 2>> clip_contacts(const FootPoints& left, const FootPoints& right, float fps,
                                                  float height, float speed, int median_width, float mean_root_speed,
                                                  bool* running) {
  auto c = compute_contacts(left, right, fps, height, speed, median_width);
  if (running) *running = false;
  if (!(mean_root_speed > 1.5f) || c.empty()) return c;
  int on[2] = {0, 0};
  for (const auto& k : c) on[0] += k[0], on[1] += k[1];
  const int n = static_cast<int>(c.size());
  if (std::min(on[0], on[1]) >= 0.15 * n) return c;
  if (running) *running = true;
  return compute_contacts(left, right, fps, height, std::max(speed, 0.1f * mean_root_speed), 5, true);
}

}  // namespace mmrl
