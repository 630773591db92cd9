// How the force phase's first pair loop runs: over every listed pair, in reduction
// blocks, one contiguous run of blocks per thread. The contact law plugs in as a Law type
// (effects/contact_forces.cpp has the Hertz–Mindlin one); everything else here is
// scheduling, which a law never sees:
//  * pass 1 sorts a block's pairs into touching and apart by geometry, asking ahead for
//    the positions it will read (gathers through i and j that no hardware prefetcher
//    follows), and lets the law forget what a pair that just opened held;
//  * pass 2 runs the law over the touching pairs in batches: load each pair's inputs,
//    evaluate the batch, store its results;
//  * on the way it lists the touching slots for the force gather, the slots whose j lies
//    in a later thread's particles (with copies of their force and torque on j, so that
//    thread's gather reads a few lines in order), the block sums of the Love–Weber stress
//    when a stress servo reads them, and the deepest overlap when a guard checks it.
//
// A Law provides:
//   using Batch;                        its structure-of-arrays batch (Batch::capacity)
//   static constexpr bool reads_motion, reads_spin, has_torques;
//   Law(World&, const typename Law::Table&)   this thread's copy of every constant
//   void open(std::size_t q, Index i, Index j)  pair q touched last step and is apart now
//   void load(Batch&, std::size_t lane, std::size_t q, Index i, Index j, const Vec3& d)
//   void evaluate(Batch&)
//   StoredPair store(const Batch&, std::size_t lane, std::size_t q)   writes the pair's
//        history and torque slots, returns its normal force, stiffness and force on i
#pragma once
#include <algorithm>
#include <array>

#include "core/guards.hpp"
#include "core/pair_stress.hpp"
#include "core/parallel.hpp"
#include "core/prefetch.hpp"
#include "core/world.hpp"

namespace hydem::loops {

struct StoredPair {
  double fn = 0, kn = 0;
  Vec3 force = Vec3::Zero();
};

namespace detail {

// How far ahead the kernel asks for the lines it will read: the positions of the pair
// this many pairs ahead in pass 1, the velocities and spins of the touching pair this
// many touching pairs ahead in pass 2 (how the distances were chosen: bench/log.md).
constexpr std::size_t positions_ahead = 24;
constexpr std::size_t motion_ahead = 8;

// Appends the crossing pairs among a batch's n touching slots to the block's list at
// q_begin, which holds n_crossing: those with fn != 0 whose j lies at or past
// cuts[chunk], the end of i's chunk of the particle loops (chunk follows i, which only
// grows). Out of line, so that the kernel's loops compile as they do without it.
template <bool Torques>
[[gnu::noinline]] std::size_t list_crossing(Pairs& c, const std::size_t* cuts, const Index* slots, std::size_t n,
                                            std::size_t q_begin, std::size_t n_crossing, std::size_t& chunk) {
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t q = slots[k];
    const Index i = c.i[q], j = c.j[q];
    while (i >= cuts[chunk]) ++chunk;
    if (j < cuts[chunk] || c.fn[q] == 0) continue;
    const std::size_t r = q_begin + n_crossing++;
    c.crossing[r] = Index(q);
    c.crossing_j[r] = j;
    c.crossing_force[r] = c.force[q];
    if constexpr (Torques) c.crossing_torque_j[r] = c.torque_j[q];
  }
  return n_crossing;
}

// The reduction blocks [b0, b1), on the thread that runs them. The law is this thread's
// own copy, taken from the world, not read through references into the calling thread's
// stack frame, whose lines that thread keeps writing.
template <class Law, bool Stress>
void kernel_blocks(World& w, const typename Law::Table& table, KernelStress* ks, std::size_t b0, std::size_t b1,
                   bool track_overlap) {
  using Batch = typename Law::Batch;
  Particles& p = w.particles;
  Pairs& c = w.pairs;
  const Mat3 H = w.cell.H;
  Law law(w, table);
  const std::size_t n_pairs = c.size();
  constexpr std::size_t block = parallel::reduction_block;
  KernelOverlap& ko = w.kernel_overlap;
  // Pass 2's motion hints are for 2+ threads, where touching pairs read lines the other
  // core wrote; at 1 thread there is nothing for them to hide.
  const bool ask_motion_ahead = parallel::threads() > 1;
  const std::size_t q_last = std::min(n_pairs, b1 * block);
  // The particle loops' chunk starts (a crossing pair's j lies past its i's chunk).
  const std::size_t* const cuts = c.crossing_cuts.data();
  const bool any_crossing = c.crossing_cuts.size() > 2;
  Batch batch;  // this thread's, on its stack
  for (std::size_t blk = b0; blk < b1; ++blk) {
    // Summed in memory, not registers: a 12-double accumulator held in registers across
    // the pair loop would crowd out the law's own values. In this thread's stack, not in
    // ks.blocks: two 96-byte block sums share a cache line, so the threads' neighbouring
    // blocks would pull that line back and forth on every touching pair.
    PairStressSum block_sum;
    PairStressSum* const stress = Stress ? &block_sum : nullptr;
    const std::size_t q_begin = blk * block;
    const std::size_t q_end = std::min(n_pairs, q_begin + block);
    // Pass 1 sorts the block's pairs into touching and apart: a branch on that in the
    // law's loop mispredicts about every other pair in a dense packing. The touching ones
    // keep their ascending order (so the stress sums add in the same order) and their
    // branch vector, formed once.
    std::array<Index, block> touching_q;
    std::array<Vec3, block> touching_d;
    std::size_t n_touching = 0;
    for (std::size_t q = q_begin; q < q_end; ++q) {
      if (q + positions_ahead < q_last) {
        prefetch_for_read(&p.x[c.j[q + positions_ahead]]);
        prefetch_for_read(&p.x[c.i[q + positions_ahead]]);
      }
      const Index i = c.i[q], j = c.j[q];
      const Vec3 d = p.x[j] + H * c.shift[q].cast<double>() - p.x[i];
      const double sum_r = p.radius[i] + p.radius[j];
      const bool apart = d.squaredNorm() >= sum_r * sum_r;  // NaN counts as touching, for the guards
      touching_q[n_touching] = Index(q);
      touching_d[n_touching] = d;
      n_touching += !apart;
      // Slots of separated pairs are already zero unless they touched last step:
      // skipping the writes keeps the kernel's memory traffic for listed-but-apart
      // pairs (most pairs in hydrate scenes) to reads only. Rare, so predicted.
      if (apart & (c.fn[q] != 0)) {
        law.open(q, i, j);
        forget_history(c, q);
        c.sliding[q] = 0;
        if constexpr (Law::has_torques) {
          c.torque_i[q].setZero();
          c.torque_j[q].setZero();
        }
      }
    }
    // The block's touching slots, for the force gather.
    std::copy(touching_q.begin(), touching_q.begin() + n_touching, c.touching.begin() + q_begin);
    c.n_touching[blk] = static_cast<Index>(n_touching);
    // The end of the chunk of the pairs' i so far, as an index into cuts (i only grows).
    std::size_t chunk = 1;
    std::size_t n_crossing = 0;
    for (std::size_t k0 = 0; k0 < n_touching; k0 += Batch::capacity) {
      const std::size_t k1 = std::min(n_touching, k0 + Batch::capacity);
      batch.size = k1 - k0;
      for (std::size_t k = k0; k < k1; ++k) {
        if constexpr (Law::reads_motion)
          if (ask_motion_ahead && k + motion_ahead < n_touching) {
            const std::size_t ahead = touching_q[k + motion_ahead];
            prefetch_for_read(&p.v[c.j[ahead]]);
            prefetch_for_read(&p.v[c.i[ahead]]);
            if constexpr (Law::reads_spin) {
              prefetch_for_read(&p.omega[c.j[ahead]]);
              prefetch_for_read(&p.omega[c.i[ahead]]);
            }
          }
        const std::size_t q = touching_q[k];
        law.load(batch, k - k0, q, c.i[q], c.j[q], touching_d[k]);
      }
      law.evaluate(batch);
      for (std::size_t k = k0; k < k1; ++k) {
        const std::size_t q = touching_q[k];
        const Vec3& d = touching_d[k];
        // Branch vectors are read only where fn > 0 (stress, fabric, guards): writing them
        // for separated pairs would double the kernel's memory traffic in hydrate scenes.
        c.branch[q] = d;
        const StoredPair r = law.store(batch, k - k0, q);
        c.force[q] = r.force;
        // The full pass skips fn <= 0 (a touching pair whose force rounds to zero).
        if constexpr (Stress)
          if (!(r.fn <= 0)) add_pair_stress(*stress, r.force, d, d, r.kn);
      }
      // The batch's crossing pairs, for a later thread's gather (none at one thread).
      if (any_crossing)
        n_crossing = list_crossing<Law::has_torques>(c, cuts, touching_q.data() + k0, k1 - k0, q_begin, n_crossing, chunk);
    }
    c.n_crossing[blk] = static_cast<Index>(n_crossing);
    if constexpr (Stress) ks->blocks[blk] = block_sum;
    // On a step with an overlap check: the guard's own loop over the block's slots, just
    // written and still in L1 (the branch stored is the d above). Kept out of the loop
    // above, whose code it would weigh on even on the steps without a check.
    if (track_overlap) {
      KernelOverlap::Block deepest;
      deepen_over_slots(w, q_begin, q_end, deepest);
      ko.blocks[blk] = deepest;
    }
  }
}

template <class Law, bool Stress>
void run_blocks(World& w, const typename Law::Table& table, parallel::RunBalance& balance, KernelStress* ks) {
  const std::size_t n_pairs = w.pairs.size();
  constexpr std::size_t block = parallel::reduction_block;
  const std::size_t n_blocks = (n_pairs + block - 1) / block;
  if constexpr (Stress) ks->blocks.resize(n_blocks);
  KernelOverlap& ko = w.kernel_overlap;
  const bool track_overlap = ko.wanted_step == w.step;  // an overlap check is due
  if (track_overlap) ko.blocks.assign(n_blocks, KernelOverlap::Block{});
  Pairs& c = w.pairs;
  c.touching.resize(n_pairs);
  c.n_touching.resize(n_blocks);
  parallel::particle_cuts(w.particles.size(), c.crossing_cuts);
  if (c.crossing_cuts.size() > 2) {  // none cross at one thread
    c.crossing.resize(n_pairs);
    c.crossing_j.resize(n_pairs);
    c.crossing_force.resize(n_pairs);
    if (w.particles.has_rotation()) c.crossing_torque_j.resize(n_pairs);
  }
  c.n_crossing.resize(n_blocks);
  // One run of whole blocks per thread, cut where the last steps' times say the runs take
  // equal time (pairs are sorted by i, so a thread's pairs are mostly its own particles').
  parallel::for_balanced_runs(n_blocks, balance, [&](std::size_t b0, std::size_t b1) {
    kernel_blocks<Law, Stress>(w, table, ks, b0, b1, track_overlap);
  });
  c.touching_stamp.set(w.step, n_pairs);
  c.crossing_stamp.set(w.step, n_pairs);
  c.kernel_forces_stamp.set(w.step, n_pairs);
  if (track_overlap)
    ko.stamp.set(w.step, n_pairs);
  else
    ko.stamp.clear();
  if constexpr (Stress) ks->stamp.set(w.step, n_pairs);
}

}  // namespace detail

// Runs Law over every listed pair and lists what the later loops and the gather read.
// With sums (a stress servo reads them), also forms this step's Love–Weber block sums,
// so that the servo needs no second pass over the pairs; each thread runs whole blocks,
// so the sums are the same for any thread count. Clump members' carried branches move
// before the servo reads the sums, so clumped scenes leave them to the servo's own pass.
template <class Law>
void run_touching_pair_kernel(World& w, const typename Law::Table& table, parallel::RunBalance& balance,
                              KernelStress* sums) {
  if (sums) sums->stamp.clear();
  if (sums && !w.has_clumps())
    detail::run_blocks<Law, true>(w, table, balance, sums);
  else
    detail::run_blocks<Law, false>(w, table, balance, nullptr);
}

}  // namespace hydem::loops
