// Geometry of two spheres, written once: every stage, guard and check that needs a pair's
// overlap calls this, so that they agree bit for bit.
#pragma once

namespace hydem {

// Overlap u of two spheres of radii ri, rj whose centres are dist apart (> 0: touching).
inline double overlap(double ri, double rj, double dist) { return (ri + rj) - dist; }

}  // namespace hydem
