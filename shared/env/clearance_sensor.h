#pragma once
// Clearance rays: for each of `rays` headings around the character (in its root frame) and each walking
// speed, how soon a character walking straight that way would touch a disc, the discs moving on at
// their velocity. It is the look-ahead the planner does by simulation (about 2 s of foresight and the
// discs' motion are what its success needs), written as an observation: the same information as the
// predicted occupancy planes, in the action's own terms (where can I walk, and for how long).
//
// Value per ray = 1 - t / horizon, t the first contact time clamped to [0, horizon] (1: touching now,
// 0: free for the whole horizon). Last value: the same for standing still. The discs' bounces off the
// arena walls are ignored (at 0.8 m/s a disc moves 1.6 m in 2 s; the arena is 16 m).
// Layout: out[s * rays + k] for speed s and heading k at angle 2 pi k / rays from the root's forward
// towards its left (+X), then out[speeds * rays] for standing still.
#include <vector>

#include "shared/env/obstacle_field.h"

namespace mmrl {

struct ClearanceConfig {
  int rays = 0;                          // 0: no clearance slice in the observation
  std::vector<float> speeds = {0.8f, 1.6f};  // m/s: a walk and the teacher's pace
  float horizon = 2.0f;                  // seconds
  int size() const { return rays > 0 ? rays * static_cast<int>(speeds.size()) + 1 : 0; }
};

void validate(const ClearanceConfig& c);  // throws std::invalid_argument with the reason

// First time in [0, horizon] at which a disc of radius `radius` moving at `relative_velocity` from
// `offset` (its centre minus the character's) reaches the origin, or horizon if it does not.
float first_contact_time(const Vec2& offset, const Vec2& relative_velocity, float radius, float horizon);

// Fills out[c.size()] for a character of radius `character_radius` at ground position `root` whose root
// frame has world directions `forward` (+Z) and `left` (+X).
void sense_clearance(const ClearanceConfig& c, const std::vector<Obstacle>& obstacles, const Vec2& root,
                     const Vec2& forward, const Vec2& left, float character_radius, float* out);

}  // namespace mmrl
