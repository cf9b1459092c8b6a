#include "shared/synth/root_path.h"

namespace mmrl::synth {

static SynthSegment segment_of(const Command& c, int first, int last) {
  return {c.kind, first, last, c.speed, (c.turn + c.yaw_rate * c.duration) / kDeg};
}

std::vector<RootFrame> simulate_root(const std::vector<Command>& commands, double fps, int frames,
                                     std::vector<SynthSegment>* segments) {
  std::vector<RootFrame> out(static_cast<size_t>(frames));
  if (commands.empty() || frames <= 0) return out;
  const double dt = 1.0 / fps;
  RootFrame s;
  double yaw_v = 0.0;           // facing spring velocity
  double goal_facing = 0.0;     // where the command wants to face
  double desired_facing = 0.0;  // goal followed at a limited rate (people do not snap round)
  size_t c = 0;
  int command_start = 0;
  double command_end_time = commands[0].duration;
  goal_facing += commands[0].turn;
  for (int i = 0; i < frames; ++i) {
    const double t = i * dt;
    while (t >= command_end_time && c + 1 < commands.size()) {
      if (segments)
        segments->push_back(segment_of(commands[c], command_start, i));
      ++c;
      command_start = i;
      command_end_time += commands[c].duration;
      goal_facing += commands[c].turn;
    }
    const Command& cmd = commands[c];
    goal_facing += cmd.yaw_rate * dt;

    // Turning fast at speed needs lateral acceleration people do not have: cap the rate by speed.
    const double speed_now = s.vel.norm();
    const double max_rate = std::min(cmd.max_turn_rate, 6.0 / (speed_now + 0.5));
    const double remaining = goal_facing - desired_facing;
    desired_facing += std::max(-max_rate * dt, std::min(max_rate * dt, remaining));

    // Slow down through sharp turns, as people do.
    const double turn_left = std::abs(goal_facing - desired_facing);
    const double speed = cmd.speed * (1.0 - 0.5 * clamp01(turn_left / kPi));
    const V3 v_goal = speed * forward_of(desired_facing + cmd.move_dir);

    const bool braking = v_goal.norm() < speed_now - 0.05;
    // Runners need a few strides to stop.
    const double halflife = braking ? (speed_now > 2.2 ? 0.5 : 0.28) : (cmd.speed > 2.2 ? 0.45 : 0.35);
    s.pos.y() = 0.0;
    spring_character(s.pos, s.vel, s.acc, v_goal, halflife, dt);
    spring_damper(s.yaw, yaw_v, desired_facing, 0.15, dt);
    s.yaw_rate = yaw_v;
    out[static_cast<size_t>(i)] = s;
  }
  if (segments) segments->push_back(segment_of(commands[c], command_start, frames));
  return out;
}

RootFrame sample_root(const std::vector<RootFrame>& path, double frame) {
  const double last = static_cast<double>(path.size() - 1);
  frame = std::max(0.0, std::min(last, frame));
  const size_t i0 = static_cast<size_t>(std::floor(frame));
  const size_t i1 = std::min(i0 + 1, path.size() - 1);
  const double a = frame - static_cast<double>(i0);
  RootFrame r = path[i0];
  const RootFrame& b = path[i1];
  r.pos += (b.pos - r.pos) * a;
  r.vel += (b.vel - r.vel) * a;
  r.acc += (b.acc - r.acc) * a;
  r.yaw += (b.yaw - r.yaw) * a;
  r.yaw_rate += (b.yaw_rate - r.yaw_rate) * a;
  return r;
}

}  // namespace mmrl::synth
