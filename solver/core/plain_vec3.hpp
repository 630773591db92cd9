// A 3-vector of three plain doubles with the member names of Eigen's Vector3d (dot,
// cross, squaredNorm), so that the contact law's templates (laws/coulomb_friction.hpp)
// run on it unchanged. Loops over structure-of-arrays batches use it: the compiler turns
// its components into scalars and vectorises such a loop across pairs, which it does not
// do with Eigen's types. Each operation is the same IEEE operation, in the same order, as
// Eigen's on Vector3d, so both give the same bits.
#pragma once

namespace hydem {

struct PlainVec3 {
  double x = 0, y = 0, z = 0;

  double dot(const PlainVec3& b) const { return x * b.x + y * b.y + z * b.z; }
  double squaredNorm() const { return x * x + y * y + z * z; }
  PlainVec3 cross(const PlainVec3& b) const { return {y * b.z - z * b.y, z * b.x - x * b.z, x * b.y - y * b.x}; }
  PlainVec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  PlainVec3& operator+=(const PlainVec3& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  PlainVec3& operator-=(const PlainVec3& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
};

inline PlainVec3 operator+(const PlainVec3& a, const PlainVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline PlainVec3 operator-(const PlainVec3& a, const PlainVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline PlainVec3 operator-(const PlainVec3& a) { return {-a.x, -a.y, -a.z}; }
inline PlainVec3 operator*(double s, const PlainVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline PlainVec3 operator*(const PlainVec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline PlainVec3 operator/(const PlainVec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }

// a where take_a, else b: one select per component, which the compiler turns into vector
// blends (a select of the whole struct it leaves as a branch).
inline PlainVec3 select(bool take_a, const PlainVec3& a, const PlainVec3& b) {
  return {take_a ? a.x : b.x, take_a ? a.y : b.y, take_a ? a.z : b.z};
}

}  // namespace hydem
