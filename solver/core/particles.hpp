// Structure-of-arrays particle store. Arrays that only some effects need (spin, torque,
// rotational inertia) stay empty unless the scene declares an effect that allocates them.
#pragma once
#include <cstdint>

#include "core/types.hpp"

namespace hydem {

struct Particles {
  // Always present.
  Vec3Array x;                   // position [m], Cartesian; wrapped at neighbor rebuilds
  Vec3Array v;                   // fluctuating velocity v' [m/s] (total = v' + L x)
  Vec3Array f;                   // force [N], rebuilt every step
  std::vector<double> radius;    // [m]
  std::vector<double> mass;      // physical mass [kg]
  std::vector<double> inv_mass;  // inverse *inertial* mass (mass scaling acts here)
  std::vector<std::uint16_t> material;
  std::vector<std::uint16_t> group;

  // Allocated by the rotation effect only.
  Vec3Array omega;                  // angular velocity [rad/s]
  Vec3Array torque;                 // [N m]
  std::vector<double> inv_inertia;  // inverse inertial moment (sphere: 2/5 m r^2)

  std::size_t size() const { return x.size(); }
  bool has_rotation() const { return !omega.empty(); }

  // Calls visit on every per-particle array, allocated or not: the one list of them for
  // code that renumbers or drops particles (spatial_order, seeding's pore-filling removal).
  template <class Visit>
  void for_each_array(Visit&& visit) {
    visit(x), visit(v), visit(f), visit(radius), visit(mass), visit(inv_mass), visit(material), visit(group);
    visit(omega), visit(torque), visit(inv_inertia);
  }

  // Appends a sphere at rest; mass is filled by `assign_masses`.
  void add(const Vec3& pos, double r, std::uint16_t mat, std::uint16_t grp) {
    x.push_back(pos);
    v.push_back(Vec3::Zero());
    f.push_back(Vec3::Zero());
    radius.push_back(r);
    mass.push_back(0.0);
    inv_mass.push_back(0.0);
    material.push_back(mat);
    group.push_back(grp);
    if (has_rotation()) {
      omega.push_back(Vec3::Zero());
      torque.push_back(Vec3::Zero());
      inv_inertia.push_back(0.0);
    }
  }

  void allocate_rotation() {
    omega.assign(size(), Vec3::Zero());
    torque.assign(size(), Vec3::Zero());
    inv_inertia.assign(size(), 0.0);
  }

  void release_rotation() {
    Vec3Array().swap(omega);
    Vec3Array().swap(torque);
    std::vector<double>().swap(inv_inertia);
  }
};

}  // namespace hydem
