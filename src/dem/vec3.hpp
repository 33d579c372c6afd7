#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross

namespace asbal::dem {

using Vec3 = Eigen::Vector3d;

// The dot product summed left to right, whatever Eigen's vectorisation does: the engine's pair loops
// and the contact law use it so that they round alike.
inline double dot3(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }

}  // namespace asbal::dem
