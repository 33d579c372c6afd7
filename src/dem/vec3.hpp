#pragma once

#include <Eigen/Core>

namespace asbal::dem {

using Vec3 = Eigen::Vector3d;

}  // namespace asbal::dem
