#include "shared/env/clearance_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mmrl {

void validate(const ClearanceConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("ClearanceConfig: " + what); };
  if (c.rays < 0 || c.rays > 360) fail("rays must be in 0..360");
  if (c.rays > 0 && c.speeds.empty()) fail("give at least one speed");
  for (float s : c.speeds)
    if (!(s > 0.0f) || !std::isfinite(s)) fail("speeds must be > 0");
  if (!(c.horizon > 0.0f) || !std::isfinite(c.horizon)) fail("horizon must be > 0");
}

float first_contact_time(const Vec2& offset, const Vec2& relative_velocity, float radius, float horizon) {
  // |offset + v t| = radius: a t^2 + 2 b t + c = 0.
  const float c = offset.squaredNorm() - radius * radius;
  if (c <= 0.0f) return 0.0f;  // touching already
  const float a = relative_velocity.squaredNorm();
  const float b = offset.dot(relative_velocity);
  if (b >= 0.0f || a <= 0.0f) return horizon;  // not closing in
  const float disc = b * b - a * c;
  if (disc < 0.0f) return horizon;  // passes by
  const float t = (-b - std::sqrt(disc)) / a;
  return std::min(t, horizon);
}

void sense_clearance(const ClearanceConfig& c, const std::vector<Obstacle>& obstacles, const Vec2& root,
                     const Vec2& forward, const Vec2& left, float character_radius, float* out) {
  const int speeds = static_cast<int>(c.speeds.size());
  auto earliest = [&](const Vec2& velocity) {
    float t = c.horizon;
    for (const Obstacle& o : obstacles)
      t = std::min(t, first_contact_time(o.position - root, o.velocity - velocity, o.radius + character_radius, t));
    return 1.0f - t / c.horizon;
  };
  constexpr float kTwoPi = 6.28318530717959f;
  for (int k = 0; k < c.rays; ++k) {
    const float a = kTwoPi * static_cast<float>(k) / static_cast<float>(c.rays);
    const Vec2 heading = std::cos(a) * forward + std::sin(a) * left;
    for (int s = 0; s < speeds; ++s) out[s * c.rays + k] = earliest(c.speeds[static_cast<size_t>(s)] * heading);
  }
  if (c.rays > 0) out[speeds * c.rays] = earliest(Vec2::Zero());
}

}  // namespace mmrl
