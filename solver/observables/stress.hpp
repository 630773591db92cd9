// Love–Weber stress of the periodic cell, soil-mechanics sign (compression positive):
//   sigma = (1/V) sum_contacts f_j (x) d,   f_j = force on j, d = x_j + H n - x_i,
// with d measured between body centres for clump members (d + e_j - e_i, e = member
// offset from its clump's centre): a clump's internal forces are not contacts.
// Also the cell's axial stiffness estimate used by the stress servo:
//   K_k = (1/V) sum k_n d_k^4 / |d|^2   (d sigma_kk / d eps_kk under affine strain).
#pragma once
#include <cstddef>

#include "core/pair_stress.hpp"
#include "core/types.hpp"

namespace hydem {

struct World;

struct StressState {
  Mat3 sigma = Mat3::Zero();     // [Pa], soil sign
  Vec3 stiffness = Vec3::Zero(); // [Pa]
};

// The full pass over the pair store.
StressState love_weber_stress(const World& w);

// Adds the touching pairs [b, e) to sum in ascending q, from the stored slots: the full
// pass's loop, and the contact kernel's for a block split between two threads' runs.
void add_slot_stress(const World& w, std::size_t b, std::size_t e, PairStressSum& sum);

// The same value, bit for bit, from the block sums the contact kernel formed this step
// (core/pair_stress.hpp; null: none) when they are current; otherwise the full pass. For
// stages that run after this step's force phase (the stress servo).
StressState stress_of_this_step(const World& w, const KernelStress* sums);
bool kernel_stress_current(const World& w, const KernelStress* sums);

}  // namespace hydem
