#pragma once
// The 27-dimensional matching feature (paper: character feature c + trajectory t),
// every value in the simulation root's local frame.
namespace mmrl::feature {

constexpr int kLeftFootPos = 0;    // 3
constexpr int kRightFootPos = 3;   // 3
constexpr int kLeftFootVel = 6;    // 3
constexpr int kRightFootVel = 9;   // 3
constexpr int kHipVel = 12;        // 3
constexpr int kTrajPos = 15;       // (x,z) at +20,+40,+60 frames: 6
constexpr int kTrajDir = 21;       // facing (x,z) at +20,+40,+60 frames: 6
constexpr int kDims = 27;

constexpr int kCharacterBegin = 0, kCharacterDims = 15;   // c
constexpr int kTrajectoryBegin = 15, kTrajectoryDims = 12; // t = the RL action
constexpr int kTrajectoryOffsets[3] = {20, 40, 60};       // frames ahead at 60 fps

// Blocks normalized together (one scale per block, as in Holden's code).
struct Block { int begin, dims; const char* name; };
constexpr Block kBlocks[7] = {
    {kLeftFootPos, 3, "left_foot_position"}, {kRightFootPos, 3, "right_foot_position"},
    {kLeftFootVel, 3, "left_foot_velocity"}, {kRightFootVel, 3, "right_foot_velocity"},
    {kHipVel, 3, "hip_velocity"},            {kTrajPos, 6, "trajectory_position"},
    {kTrajDir, 6, "trajectory_direction"}};

}  // namespace mmrl::feature
