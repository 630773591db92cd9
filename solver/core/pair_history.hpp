// The per-pair history: what a pair slot keeps from one step to the next. Each line
// declares one field, and everything that handles history reads this list: the pair
// store's members (core/contacts.hpp), the neighbor rebuild (carried to the same (i, j)
// in the new list), seeding (kept with the pairs it keeps), the contact kernel (zeroed
// when the pair opens) and the state file and checkpoint (/contacts/<name>).
//
//   X(type, name, storage, owner)
//   type:    Vec3, Vec4 or double
//   storage: stored          - every state file holds it; always allocated
//            zeros_if_absent - always allocated; a state file without it (an older
//                              format) gives zeros
//            when_used       - allocated by the effect that uses it, which also resets it
//                              when the pair opens; carried and stored while allocated,
//                              so it costs nothing otherwise
//   owner:   the effect a when_used field belongs to ("" for the others): assembling a
//            scene that does not declare it drops the field (a state saved with the effect
//            and loaded without it carries no stale springs)
// A new field is one line here; a when_used field's effect sizes it to the pair count.
#pragma once

#define HYDEM_PAIR_HISTORY(X)                                                                  \
  X(Vec3, ft, stored, "")          /* tangential spring force acting on i [N] */               \
  X(Vec3, normal, stored, "")      /* contact normal (i -> j) at the last step; 0 when apart */ \
  X(double, fn, stored, "")        /* normal force [N]; > 0 marks a pair that touched last step */ \
  X(double, kn, zeros_if_absent, "") /* last normal stiffness [N/m], for the spring's energy */  \
  X(Vec3, force, stored, "")       /* last total force on i [N]: observables of a loaded state */ \
  X(Vec4, rolling_spring, when_used, "rolling_resistance") /* rolling_resistance: moment on i [N m], its stiffness [N m] */
