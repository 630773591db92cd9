// How a force-phase pair loop after the contact kernel runs (rolling resistance, contact
// dashpots, bonds): over the slots in chunks, each slot written only by its own index, with what
// it writes declared (Stage::pair_slot_writes). The kernel's copies that such a write
// makes stale are dropped here: its copies of the crossing slots' force and torque for
// the gather, and, when forces change, its stress block sums. The gather and the stress
// servo then read the slots.
#pragma once
#include <algorithm>
#include <cstddef>

#include "core/parallel.hpp"
#include "core/stage.hpp"
#include "core/world.hpp"

namespace hydem::loops {

inline void note_slot_writes(World& w, PairSlotWrites writes) {
  if (writes.force || writes.torque) w.pairs.crossing_stamp.clear();
  if (writes.force) w.pairs.kernel_forces_stamp.clear();
}

// body(begin, end) over the slots [0, m), in chunks of about parallel::pair_grain.
template <class Body>
void for_slot_ranges(World& w, PairSlotWrites writes, Body&& body) {
  note_slot_writes(w, writes);
  parallel::for_range(w.pairs.size(), parallel::pair_grain, body);
}

// A deterministic reduction over the slots (parallel::reduce's blocks and order).
template <class T, class Partial, class Combine>
T reduce_over_slots(World& w, PairSlotWrites writes, T identity, Partial partial, Combine combine) {
  note_slot_writes(w, writes);
  return parallel::reduce(w.pairs.size(), identity, partial, combine);
}

// What a loop run by for_slot_blocks_holding_apart writes through: each slot's force on
// i and torques are added to what the kernel wrote when the spheres touch; a slot whose
// spheres are apart gets them, with its branch, and is held for this step, so that the
// gather, the stress and the energy ledger count it.
class SlotAdder {
 public:
  SlotAdder(Pairs& c, std::size_t block_begin, bool torques) : c_(c), base_(block_begin), torques_(torques) {}

  void add(std::size_t q, const Vec3& d, const Vec3& force, const Vec3& torque_i, const Vec3& torque_j) {
    if (c_.fn[q] > 0) {
      c_.force[q] += force;
      if (torques_) {
        c_.torque_i[q] += torque_i;
        c_.torque_j[q] += torque_j;
      }
      return;
    }
    c_.force[q] = force;
    c_.branch[q] = d;
    if (torques_) {
      c_.torque_i[q] = torque_i;
      c_.torque_j[q] = torque_j;
    }
    c_.held[q] = 1;
    c_.held_slots[base_ + n_held_++] = Index(q);
  }
  Index held_count() const { return Index(n_held_); }

 private:
  Pairs& c_;
  std::size_t base_;
  bool torques_;
  std::size_t n_held_ = 0;
};

// body(begin, end, adder) over the slots, one reduction block per call, for a loop whose
// forces may act between spheres that are apart. The slots it held at the last step (no
// rebuild since) start this one with no force, so that one it lets go carries none.
template <class Body>
void for_slot_blocks_holding_apart(World& w, PairSlotWrites writes, Body&& body) {
  note_slot_writes(w, writes);
  Pairs& c = w.pairs;
  const std::size_t m = c.size();
  constexpr std::size_t block = parallel::reduction_block;
  const std::size_t n_blocks = (m + block - 1) / block;
  const bool torques = w.particles.has_rotation() && c.torque_i.size() == m;
  if (c.held.size() == m) {
    for (std::size_t q = 0; q < m; ++q)
      if (c.held[q] && !(c.fn[q] > 0)) {
        c.force[q].setZero();
        if (torques) {
          c.torque_i[q].setZero();
          c.torque_j[q].setZero();
        }
      }
  }
  c.held.assign(m, 0);
  c.held_slots.resize(m);
  c.n_held.assign(n_blocks, 0);
  parallel::for_range(n_blocks, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t blk = b0; blk < b1; ++blk) {
      const std::size_t q_begin = blk * block;
      SlotAdder adder(c, q_begin, torques);
      body(q_begin, std::min(m, q_begin + block), adder);
      c.n_held[blk] = adder.held_count();
    }
  });
  c.held_stamp.set(w.step, m);
}

}  // namespace hydem::loops
