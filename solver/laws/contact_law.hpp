// What a scene declares of the contact law beyond the Hertz normal force, which is always
// there: assembly reads it from the declarations (coulomb_friction and its spring_frame, contact_damping's ratio)
// and hands it to the stages that evaluate or measure the law (contact_forces,
// energy_ledger, stiffness_time_step). Whether spheres spin is the particles' own state
// (Particles::has_rotation: allocated only when rotation is declared), not part of it.
#pragma once

namespace hydem {

struct ContactLaw {
  bool friction = false;       // coulomb_friction: the Mindlin spring, capped at mu F_n
  bool spring_rotates = true;  // its spring_frame: rotate with the contact plane (true) or project
  double dashpot_ratio = 0;    // contact_damping's damping ratio (0: no dashpots)
  bool dashpot_tangential = false;  // and whether it has the tangential one
};

}  // namespace hydem
