#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross

namespace asbal::dem {

using Vec3 = Eigen::Vector3d;

}  // namespace asbal::dem
