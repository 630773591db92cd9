// Basic numeric types shared by every part of the solver.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace hydem {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Vec3i = Eigen::Vector3i;
using Index = std::uint32_t;

// Aligned storage is not needed for Vector3d (not a vectorisable fixed size), so a
// plain std::vector is safe.
using Vec3Array = std::vector<Vec3>;
// Vector4d is a vectorisable fixed size: C++17's aligned new gives std::vector its alignment.
using Vec4Array = std::vector<Vec4>;

}  // namespace hydem
