// What a scene declares of the contact law beyond the Hertz normal force, which is always
// there: assembly reads it from the declarations (coulomb_friction and its spring_frame)
// and hands it to the stages that evaluate or measure the law (contact_forces,
// energy_ledger, stiffness_time_step). Whether spheres spin is the particles' own state
// (Particles::has_rotation: allocated only when rotation is declared), not part of it.
#pragma once

namespace hydem {

struct ContactLaw {
  bool friction = false;       // coulomb_friction: the Mindlin spring, capped at mu F_n
  bool spring_rotates = true;  // its spring_frame: rotate with the contact plane (true) or project
};

}  // namespace hydem
