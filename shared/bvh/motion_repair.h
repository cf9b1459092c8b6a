#pragma once
// Repairing what no person does: single-frame pops, root teleports, runs of corrupt root heights, pose jumps.
// Works on a clip at its own frame rate, in metres and Y up (after unit and axis conversion).
#include <string>
#include <vector>

#include "shared/anim/skeleton.h"

namespace mmrl {

// A step (frame f -> f+1) is implausible when it is faster than a person moves, or when its velocity is far
// from the velocities of the steps around it (their median, +-3 steps): bodies accelerate, they do not jump.
struct PlausibleMotion {
  float root_speed = 12.0f;          // m/s over the ground (a sprinter's peak)
  float root_vertical_speed = 5.0f;  // m/s
  float root_jump = 2.5f;            // m/s away from the root's local median velocity
  float joint_speed = 25.0f;         // m/s of any joint relative to the root's position (root turns included)
  float joint_jump = 10.0f;          // m/s away from that joint's local median velocity
  float max_repair_seconds = 0.25f;  // a pose jump that does not come back within this is cut, not interpolated
};

struct RepairLog {
  std::vector<std::string> notes;    // one line per repair or cut, with file frame numbers
  int root_jumps = 0;                // implausible root steps replaced by the expected step
  int frames_interpolated = 0;       // frames whose pose was replaced by interpolation
  int frames_cut = 0;                // frames removed (the longest plausible stretch is kept)
};

// Root: every implausible step of the root's position is replaced by the steps around it (their median), and the frames
// after it move with it (a pop is a jump and its return; a teleport one jump; a run of corrupt heights a
// jump down and back); the longest stretch between jumps keeps its place. Pose: a jump of the body that
// comes back within max_repair_seconds is interpolated; one on the first or last frame is cut; one that does
// not come back splits the clip and the longest plausible stretch is kept. `first_frame` numbers the clip's frame 0 in the file, for the notes.
RepairLog repair_implausible_motion(const Skeleton& skeleton, Clip& clip, int first_frame = 0,
                                    const PlausibleMotion& limits = {});

// Largest speeds in a clip (m/s): root over the ground, root vertically, any joint relative to the root.
struct MotionSpeeds {
  float root = 0, root_vertical = 0, joint = 0;
  int root_frame = 0, joint_frame = 0;  // transition f -> f+1 where each peak is
};
MotionSpeeds peak_speeds(const Skeleton& skeleton, const Clip& clip);

}  // namespace mmrl
