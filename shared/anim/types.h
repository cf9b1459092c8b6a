#pragma once
// Basic math types of the core. Conventions used everywhere:
//  - metres, seconds, Y up, characters face +Z in their root frame, X is their left.
//  - quaternions are Eigen::Quaternionf (w,x,y,z), unit length, rotating local -> parent.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mmrl {

using Vec3 = Eigen::Vector3f;
using Vec2 = Eigen::Vector2f;
using Quat = Eigen::Quaternionf;

}  // namespace mmrl
