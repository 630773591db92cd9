// Pair store (structure of arrays). Every Verlet-list pair (i < j, image shift n so that
// j's image sits at x_j + H n) has a slot; a slot is a *contact* while the spheres
// overlap. Slots are sorted by (i, j), without repeats (first_slot_out_of_order below).
// Each slot is written only by the force kernel for that pair; each particle sums its
// slots in ascending slot order (the force gather walks the slots in order), which makes
// force sums independent of thread count.
#pragma once
#include <cstdint>

#include "core/kernel_stamp.hpp"
#include "core/pair_history.hpp"
#include "core/types.hpp"

namespace hydem {

enum class HistoryStorage { stored, zeros_if_absent, when_used };

template <class T>
struct PerPair;
template <>
struct PerPair<Vec3> {
  using array = Vec3Array;
  static Vec3 zero() { return Vec3::Zero(); }
};
template <>
struct PerPair<Vec4> {
  using array = Vec4Array;
  static Vec4 zero() { return Vec4::Zero(); }
};
template <>
struct PerPair<double> {
  using array = std::vector<double>;
  static double zero() { return 0.0; }
};

struct Pairs {
  // Identity, set at neighbor rebuild.
  std::vector<Index> i, j;
  std::vector<Vec3i> shift;

  // History that survives steps, rebuilds and restarts (core/pair_history.hpp).
#define HYDEM_HISTORY_MEMBER(T, name, storage, owner) PerPair<T>::array name;
  HYDEM_PAIR_HISTORY(HYDEM_HISTORY_MEMBER)
#undef HYDEM_HISTORY_MEMBER

  // Per-step results, written by the force kernel.
  Vec3Array branch;            // x_j + H n - x_i [m]; current only where fn > 0
  std::vector<std::uint8_t> sliding;  // 1 when |F_t| was capped at mu F_n
  Vec3Array torque_i, torque_j;       // allocated only when rotation is declared
  // The slots whose spheres overlap, ascending, as the force kernel found them at the
  // step of touching_stamp, by reduction block: block b's are touching[b * reduction_block
  // .. + n_touching[b]). The force gather walks these instead of every slot (most listed
  // pairs are apart in hydrate scenes).
  std::vector<Index> touching;
  std::vector<Index> n_touching;
  KernelStamp touching_stamp;
  // The touching slots whose j lies in a later thread's particles than i
  // (parallel::particle_cuts of crossing_cuts), with fn != 0, by reduction block like
  // touching, and copies of their force and torque on j: the later thread's gather reads
  // these few lines in order instead of the slots the other core wrote. Valid for the step
  // of crossing_stamp, which a later pair loop that changes the slots clears
  // (loops/slot_loops.hpp); the gather then reads the slots.
  std::vector<Index> crossing, crossing_j;
  Vec3Array crossing_force, crossing_torque_j;
  std::vector<Index> n_crossing;
  std::vector<std::size_t> crossing_cuts;
  KernelStamp crossing_stamp;
  // The step at which the slots' forces are the contact kernel's own (its stress block
  // sums hold them): cleared by a later pair loop that adds to a force.
  KernelStamp kernel_forces_stamp;

  // The slots that a pair loop after the kernel wrote this step although their spheres
  // are apart (a bond in tension): held[q] = 1, and the same slots ascending by reduction
  // block like touching, held_slots[b * reduction_block .. + n_held[b]), valid for the
  // step of held_stamp. Empty unless such a loop is declared (loops/slot_loops.hpp); a
  // rebuild renumbers the slots and starts them empty.
  std::vector<std::uint8_t> held;
  std::vector<Index> held_slots, n_held;
  KernelStamp held_stamp;

  // Incidence list: for particle p, slots incident[offset[p] .. offset[p+1]); the top
  // bit of an entry marks that p is the pair's j. Read per particle by the stiffness
  // step, sample state, seeding and the force gather (for the slots before a thread's own).
  std::vector<Index> offset;
  std::vector<Index> incident;
  static constexpr Index j_side = Index(1) << 31;

  std::size_t size() const { return i.size(); }
};

// Whether slot q carries force although its spheres are apart (Pairs::held).
inline bool held_apart(const Pairs& c, std::size_t q) { return q < c.held.size() && c.held[q]; }

// The first slot that breaks the store's order (i < j < n_particles, sorted by (i, j),
// no repeats), or size() if none does: the order the force gather relies on.
inline std::size_t first_slot_out_of_order(const Pairs& c, std::size_t n_particles) {
  for (std::size_t q = 0; q < c.size(); ++q) {
    const bool ids = c.i[q] < c.j[q] && c.j[q] < n_particles;
    const bool after = q == 0 || c.i[q - 1] < c.i[q] || (c.i[q - 1] == c.i[q] && c.j[q - 1] < c.j[q]);
    if (!ids || !after) return q;
  }
  return c.size();
}

// Calls f(name, array, storage) for every history field of the pair store, in the
// table's order.
template <class PairsT, class F>
void for_each_history(PairsT& c, F&& f) {
#define HYDEM_HISTORY_VISIT(T, name, storage, owner) f(#name, c.name, HistoryStorage::storage);
  HYDEM_PAIR_HISTORY(HYDEM_HISTORY_VISIT)
#undef HYDEM_HISTORY_VISIT
}

// Sizes the history of a store with m slots: the always-allocated fields and the
// when_used fields that `like` has in use, new slots zero.
inline void size_history(Pairs& c, std::size_t m, const Pairs& like) {
#define HYDEM_HISTORY_SIZE(T, name, storage, owner)                                              \
  if (HistoryStorage::storage != HistoryStorage::when_used || !like.name.empty())            \
    c.name.resize(m, PerPair<T>::zero());
  HYDEM_PAIR_HISTORY(HYDEM_HISTORY_SIZE)
#undef HYDEM_HISTORY_SIZE
}

// Copies slot a of `from` into slot q of `to` (sized by size_history), every field
// `from` holds for all its slots.
inline void carry_history(const Pairs& from, std::size_t a, Pairs& to, std::size_t q) {
#define HYDEM_HISTORY_CARRY(T, name, storage, owner) \
  if (from.name.size() == from.size() && q < to.name.size()) to.name[q] = from.name[a];
  HYDEM_PAIR_HISTORY(HYDEM_HISTORY_CARRY)
#undef HYDEM_HISTORY_CARRY
}

// A pair that opens forgets its history: the contact kernel zeroes the always-allocated
// fields at slot q. A when_used field is reset by its own effect, which sees the pair
// open (fn = 0) and may book what its spring held (energy ledger).
inline void forget_history(Pairs& c, std::size_t q) {
#define HYDEM_HISTORY_FORGET(T, name, storage, owner) \
  if constexpr (HistoryStorage::storage != HistoryStorage::when_used) c.name[q] = PerPair<T>::zero();
  HYDEM_PAIR_HISTORY(HYDEM_HISTORY_FORGET)
#undef HYDEM_HISTORY_FORGET
}

// Drops every when_used field whose owning effect the scene does not declare.
template <class Declared>
void drop_undeclared_history(Pairs& c, Declared declared) {
#define HYDEM_HISTORY_DROP(T, name, storage, owner)                                        \
  if (HistoryStorage::storage == HistoryStorage::when_used && !declared(owner)) \
    PerPair<T>::array().swap(c.name);
  HYDEM_PAIR_HISTORY(HYDEM_HISTORY_DROP)
#undef HYDEM_HISTORY_DROP
}

}  // namespace hydem
