#include "shared/synth/clip_plans.h"

#include <stdexcept>

namespace mmrl::synth {

namespace {

// Draws are sequenced one per statement: the order of a call's arguments is unspecified (gcc evaluates
// them right to left, clang left to right), so draws among them gave each compiler another data set.
// The order kept is the one the default data set (and the shipped policies' database) was made with.
double walk_speed(Rng& r) { return r.uniform(0.8, 1.8); }
double run_speed(Rng& r) { return r.uniform(2.5, 4.0); }
double sharp_angle(Rng& r) {
  static const double angles[] = {45.0, 90.0, 90.0, 135.0, 180.0};
  const double sign = r.sign();
  return sign * angles[r.integer(0, 4)] * kDeg;
}

Command idle(double d) { return {"idle", d}; }
Command move(const char* kind, double speed, double d, double yaw_rate = 0.0) {
  Command c;
  c.kind = kind;
  c.speed = speed;
  c.duration = d;
  c.yaw_rate = yaw_rate;
  return c;
}
Command gait(double speed, double d) { return move(speed > 2.2 ? "run" : "walk", speed, d); }
Command turn(double speed, double angle, double d) {
  Command c = move("turn", speed, d);
  c.turn = angle;
  return c;
}
Command spot_turn(double angle, Rng& r) {
  Command c;
  c.kind = "spot_turn";
  c.turn = angle;
  c.max_turn_rate = r.uniform(80.0, 130.0) * kDeg;
  c.duration = std::abs(angle) / c.max_turn_rate + 1.2;
  return c;
}
Command curve(double speed, double rate, double d) { return move("curve", speed, d, rate); }
Command offset_move(const char* kind, double speed, double dir, double d) {
  Command c = move(kind, speed, d);
  c.move_dir = dir;
  return c;
}
// Gentle random curvature for an otherwise straight stretch.
double drift(Rng& r) { return r.uniform(-8.0, 8.0) * kDeg; }

struct Builder {
  std::vector<Command> cmds;
  double total = 0.0;
  void add(const Command& c) {
    cmds.push_back(c);
    total += c.duration;
  }
};

void starts_stops(Builder& b, double seconds, Rng& r) {
  while (b.total < seconds) {
    const bool run = r.chance(0.3);
    const double v = run ? run_speed(r) : walk_speed(r);
    b.add(gait(v, r.uniform(2.0, 5.0)));
    if (r.chance(0.3)) {
      const double seconds_more = r.uniform(1.5, 3.0);
      b.add(gait(run ? run_speed(r) : walk_speed(r), seconds_more));
    }
    b.add(idle(r.uniform(1.5, 3.5)));
  }
}

void turns(Builder& b, double seconds, Rng& r) {
  double v = walk_speed(r);
  b.add(gait(v, 2.0));
  while (b.total < seconds) {
    const double turn_seconds = r.uniform(2.2, 3.0);
    b.add(turn(v, sharp_angle(r), turn_seconds));
    Command straight = gait(v, r.uniform(1.5, 3.0));
    straight.yaw_rate = drift(r);
    b.add(straight);
    if (r.chance(0.25)) v = walk_speed(r);
    if (r.chance(0.1)) b.add(idle(r.uniform(1.5, 2.5)));
  }
}

void spot_turns(Builder& b, double seconds, Rng& r) {
  while (b.total < seconds) {
    b.add(spot_turn(sharp_angle(r), r));
    b.add(idle(r.uniform(1.0, 2.5)));
    if (r.chance(0.3)) {
      const double walk_seconds = r.uniform(1.5, 3.0);
      b.add(gait(r.uniform(0.8, 1.3), walk_seconds));
      b.add(idle(r.uniform(1.2, 2.0)));
    }
  }
}

void runs(Builder& b, double seconds, Rng& r) {
  b.add(gait(walk_speed(r), 2.0));
  while (b.total < seconds) {
    const double v = run_speed(r);
    const double pick = r.uniform();
    if (pick < 0.35) {
      b.add(gait(v, r.uniform(2.0, 4.0)));
    } else if (pick < 0.65) {
      const double t = r.uniform(2.0, 4.0), sign = r.sign();
      b.add(curve(v, sign * r.uniform(15.0, 45.0) * kDeg, t));
    } else if (pick < 0.85) {
      const double t = r.uniform(2.5, 3.0), sign = r.sign();
      b.add(turn(v, sign * (r.chance(0.5) ? 45.0 : 90.0) * kDeg, t));
    } else {
      const double t = r.uniform(2.0, 3.0);
      b.add(gait(walk_speed(r), t));
      if (r.chance(0.4)) b.add(idle(r.uniform(1.5, 2.5)));
    }
  }
}

void curves(Builder& b, double seconds, Rng& r) {
  b.add(gait(walk_speed(r), 1.5));
  while (b.total < seconds) {
    const double t = r.uniform(2.0, 5.0), sign = r.sign(), angle = r.uniform(10.0, 70.0);
    b.add(curve(walk_speed(r), sign * angle * kDeg, t));
  }
}

void speeds(Builder& b, double seconds, Rng& r) {
  while (b.total < seconds) {
    const double v = r.chance(0.5) ? walk_speed(r) : run_speed(r);
    Command c = gait(v, r.uniform(2.0, 4.0));
    c.yaw_rate = drift(r);
    b.add(c);
    if (r.chance(0.1)) b.add(idle(r.uniform(1.5, 2.5)));
  }
}

void backward_sidestep(Builder& b, double seconds, Rng& r) {
  while (b.total < seconds) {
    const double pick = r.uniform();
    if (pick < 0.4) {
      const double t = r.uniform(2.0, 4.0);
      b.add(offset_move("backward", r.uniform(0.5, 1.0), kPi, t));
    } else if (pick < 0.75) {
      const double t = r.uniform(1.5, 3.0), sign = r.sign();
      b.add(offset_move("sidestep", r.uniform(0.25, 0.45), sign * 0.5 * kPi, t));
    } else {
      const double t = r.uniform(2.0, 3.0);
      b.add(gait(walk_speed(r), t));
    }
    if (r.chance(0.5)) b.add(idle(r.uniform(1.2, 2.5)));
  }
}

void wander(Builder& b, double seconds, Rng& r) {
  double v = walk_speed(r);
  b.add(gait(v, 2.0));
  while (b.total < seconds) {
    const double pick = r.uniform();
    if (pick < 0.40) {
      v = r.chance(0.8) ? walk_speed(r) : run_speed(r);
      const double t = r.uniform(1.5, 4.0);
      b.add(curve(v, r.uniform(-40.0, 40.0) * kDeg * (v > 2.2 ? 0.6 : 1.0), t));
    } else if (pick < 0.55) {
      v = run_speed(r);
      b.add(gait(v, r.uniform(2.0, 4.0)));
    } else if (pick < 0.70) {
      if (v > 2.2) v = walk_speed(r);
      const double t = r.uniform(2.2, 3.0);
      b.add(turn(v, sharp_angle(r), t));
    } else if (pick < 0.80) {
      b.add(idle(r.uniform(1.5, 3.0)));
      v = walk_speed(r);
      b.add(gait(v, r.uniform(1.5, 2.5)));
    } else if (pick < 0.88) {
      b.add(idle(1.2));
      b.add(spot_turn(sharp_angle(r), r));
      v = walk_speed(r);
      b.add(gait(v, 2.0));
    } else if (pick < 0.94) {
      const double t = r.uniform(1.5, 3.0);
      b.add(offset_move("backward", r.uniform(0.5, 1.0), kPi, t));
      b.add(idle(1.2));
    } else {
      const double t = r.uniform(1.5, 2.5), sign = r.sign();
      b.add(offset_move("sidestep", r.uniform(0.25, 0.45), sign * 0.5 * kPi, t));
      b.add(idle(1.2));
    }
  }
}

}  // namespace

const std::vector<std::string>& dedicated_clip_names() {
  static const std::vector<std::string> names = {"starts_stops", "turns", "spot_turns", "run",
                                                 "curves",       "speeds", "backward_sidestep"};
  return names;
}

ClipPlan plan_clip(const std::string& name, double seconds, Rng& rng) {
  Builder b;
  b.add(idle(rng.uniform(1.5, 2.5)));  // every clip starts from standing
  if (name == "starts_stops") starts_stops(b, seconds, rng);
  else if (name == "turns") turns(b, seconds, rng);
  else if (name == "spot_turns") spot_turns(b, seconds, rng);
  else if (name == "run") runs(b, seconds, rng);
  else if (name == "curves") curves(b, seconds, rng);
  else if (name == "speeds") speeds(b, seconds, rng);
  else if (name == "backward_sidestep") backward_sidestep(b, seconds, rng);
  else if (name.rfind("wander", 0) == 0) wander(b, seconds, rng);
  else throw std::invalid_argument("synth: unknown clip plan '" + name + "'");
  b.add(idle(3.0));  // the tail past the clip's end (cropped) lets the last steps finish
  return {name, b.cmds};
}

}  // namespace mmrl::synth
