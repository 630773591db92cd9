#include "effects/rotation_lock.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/world.hpp"

namespace hydem {

void RotationLock::setup(World& w) {
  std::vector<int> groups;
  for (const auto& g : group_names_) {
    const int idx = w.table.group_index(g);
    if (idx < 0) throw Error(ExitCode::bad_input, "effects.rotation_lock.groups: '" + g + "' is not a group of the scene");
    groups.push_back(idx);
  }
  locked_.clear();
  for (Index k = 0; k < w.particles.size(); ++k)
    if (std::find(groups.begin(), groups.end(), w.particles.group[k]) != groups.end()) locked_.push_back(k);
  for (Index k : locked_) w.particles.omega[k].setZero();
}

void RotationLock::run(World& w) {
  for (Index k : locked_) w.particles.omega[k].setZero();
}

}  // namespace hydem
