#include "effects/contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/clumps.hpp"
#include "core/parallel.hpp"
#include "core/pipeline.hpp"
#include "core/prefetch.hpp"
#include "core/world.hpp"
#include "effects/contact_batch.hpp"
#include "effects/force_gather.hpp"
#include "observables/stress.hpp"

namespace hydem {
namespace {

// How far ahead the kernel asks for the lines it will read: the positions of the pair
// this many pairs ahead in pass 1, the velocities and spins of the touching pair this
// many touching pairs ahead in pass 2. Those are gathers through i and j, which the
// hardware prefetchers cannot follow (how the distances were chosen: bench/log.md).
constexpr std::size_t positions_ahead = 24;
constexpr std::size_t motion_ahead = 8;

// Appends the crossing pairs among a batch's n touching slots (their fn in fn) to the
// block's list at q_begin, which holds n_crossing: those whose j lies at or past
// cuts[chunk], the end of i's chunk of the particle loops (chunk follows i, which only
// grows). Out of line, so that the kernel's loops compile as they do without it.
template <bool Rotation>
[[gnu::noinline]] std::size_t list_crossing(Pairs& c, const std::size_t* cuts, const Index* slots,
                                            const double* fn, std::size_t n, std::size_t q_begin,
                                            std::size_t n_crossing, std::size_t& chunk) {
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t q = slots[k];
    const Index i = c.i[q], j = c.j[q];
    while (i >= cuts[chunk]) ++chunk;
    if (j < cuts[chunk] || fn[k] == 0) continue;
    const std::size_t r = q_begin + n_crossing++;
    c.crossing[r] = Index(q);
    c.crossing_j[r] = j;
    c.crossing_force[r] = c.force[q];
    if constexpr (Rotation) c.crossing_torque_j[r] = c.torque_j[q];
  }
  return n_crossing;
}

// The reduction blocks [b0, b1) of pair_kernel, on the thread that runs them. Every
// constant the loop reads is this thread's own copy, taken from the world, not read
// through references into the calling thread's stack frame, whose lines that thread
// keeps writing.
template <bool Friction, bool Rotation, bool Stress, bool SpringRotates>
void kernel_blocks(World& w, const std::vector<hertz_mindlin::PairConstants>& table, KernelStress* ks, std::size_t b0,
                   std::size_t b1, bool track_overlap) {
  Particles& p = w.particles;
  Pairs& c = w.pairs;
  const Mat3 H = w.cell.H;
  const Mat3 L = w.cell.L;
  const double dt = w.dt;
  const std::size_t n_mat = w.table.materials.size();
  double* const loss = w.ledger.active && Friction ? w.ledger.friction_loss.data() : nullptr;
  double* const spring = w.ledger.active && Friction ? w.ledger.pair_spring_change.data() : nullptr;
  const World::Carriers carriers = w.carriers();
  const std::size_t n_pairs = c.size();
  constexpr std::size_t block = parallel::reduction_block;
  KernelOverlap& ko = w.kernel_overlap;
  // Pass 2's motion prefetch is for 2+ threads, where touching pairs read lines the other
  // core wrote; at 1 thread there is nothing for it to hide.
  const bool prefetch_motion = parallel::threads() > 1;
  const std::size_t q_last = std::min(n_pairs, b1 * block);
  // The particle loops' chunk starts (a crossing pair's j lies past its i's chunk).
  const std::size_t* const cuts = c.crossing_cuts.data();
  const bool any_crossing = c.crossing_cuts.size() > 2;
  ContactBatch batch;  // this thread's, on its stack
  for (std::size_t blk = b0; blk < b1; ++blk) {
    // Summed in memory, not registers: a 12-double accumulator held in registers across
    // the pair loop would crowd out the kernel's own values. In this
    // thread's stack, not in ks.blocks: two 96-byte block sums share a cache line, so
    // the threads' neighbouring blocks would pull that line back and forth on every
    // touching pair.
    PairStressSum block_sum;
    PairStressSum* const stress = Stress ? &block_sum : nullptr;
    const std::size_t q_begin = blk * block;
    const std::size_t q_end = std::min(n_pairs, q_begin + block);
    // Pass 1 sorts the block's pairs into touching and apart: a branch on that in the
    // contact law's loop mispredicts about every other pair in a dense packing. The
    // touching ones keep their ascending order (so the stress sums add in the same
    // order) and their branch vector, formed once.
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
        if constexpr (Friction)
          if (spring && c.kn[q] > 0)  // the opening contact drops its spring energy
            spring[q] = -hertz_mindlin::tangential_energy_from_kn(table[p.material[i] * n_mat + p.material[j]],
                                                                  c.ft[q].squaredNorm(), c.kn[q]);
        forget_history(c, q);
        c.sliding[q] = 0;
        if constexpr (Rotation) {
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
    // Pass 2 evaluates the touching pairs in batches: gather each pair's inputs, run the
    // contact law across the batch (effects/contact_batch.hpp), scatter its results.
    for (std::size_t k0 = 0; k0 < n_touching; k0 += ContactBatch::capacity) {
      const std::size_t k1 = std::min(n_touching, k0 + ContactBatch::capacity);
      batch.size = k1 - k0;
      for (std::size_t k = k0; k < k1; ++k) {
        if constexpr (Friction)
          if (prefetch_motion && k + motion_ahead < n_touching) {
            const std::size_t ahead = touching_q[k + motion_ahead];
            prefetch_for_read(&p.v[c.j[ahead]]);
            prefetch_for_read(&p.v[c.i[ahead]]);
            if constexpr (Rotation) {
              prefetch_for_read(&p.omega[c.j[ahead]]);
              prefetch_for_read(&p.omega[c.i[ahead]]);
            }
          }
        const std::size_t q = touching_q[k], b = k - k0;
        const Index i = c.i[q], j = c.j[q];
        const Vec3& d = touching_d[k];
        const auto& pc = table[p.material[i] * n_mat + p.material[j]];
        ContactBatch::put(batch.dx, batch.dy, batch.dz, b, d.x(), d.y(), d.z());
        batch.ri[b] = p.radius[i];
        batch.rj[b] = p.radius[j];
        batch.e_star[b] = pc.e_star;
        batch.g_star[b] = pc.g_star;
        batch.mu[b] = pc.friction;
        if constexpr (Friction) {
          // Velocity of j relative to i at the contact point, affine part of the image
          // pair included (of the clump centres for clump members).
          const Vec3 v = p.v[j] - p.v[i] + L * carried_branch(d, i, j, carriers.clump_of, carriers.arm);
          ContactBatch::put(batch.vx, batch.vy, batch.vz, b, v.x(), v.y(), v.z());
          const Vec3& ft = c.ft[q];
          const Vec3& n_old = c.normal[q];
          ContactBatch::put(batch.ftx, batch.fty, batch.ftz, b, ft.x(), ft.y(), ft.z());
          ContactBatch::put(batch.nx, batch.ny, batch.nz, b, n_old.x(), n_old.y(), n_old.z());
          if constexpr (Rotation) {
            const Vec3& wi = p.omega[i];
            const Vec3& wj = p.omega[j];
            ContactBatch::put(batch.wix, batch.wiy, batch.wiz, b, wi.x(), wi.y(), wi.z());
            ContactBatch::put(batch.wjx, batch.wjy, batch.wjz, b, wj.x(), wj.y(), wj.z());
          }
        }
      }
      evaluate_contact_batch<Friction, Rotation, SpringRotates>(batch, dt);
      for (std::size_t k = k0; k < k1; ++k) {
        const std::size_t q = touching_q[k], b = k - k0;
        const Vec3& d = touching_d[k];
        // Branch vectors are read only where fn > 0 (stress, fabric, guards): writing them
        // for separated pairs would double the kernel's memory traffic in hydrate scenes.
        c.branch[q] = d;
        const double kn_old = c.kn[q];
        c.fn[q] = batch.fn[b];
        c.kn[q] = batch.kn[b];
        const Vec3 force(batch.fx[b], batch.fy[b], batch.fz[b]);
        if constexpr (Friction) {
          if (spring) {  // spring energy before this step's increment minus last step's
            const auto& pc = table[p.material[c.i[q]] * n_mat + p.material[c.j[q]]];
            spring[q] = hertz_mindlin::tangential_energy(batch.carried2[b], batch.kt[b]) -
                        (kn_old > 0 ? hertz_mindlin::tangential_energy_from_kn(pc, c.ft[q].squaredNorm(), kn_old) : 0.0);
          }
          if (loss && batch.sliding[b]) loss[q] = batch.loss[b];  // energy ledger: work lost to sliding
          c.sliding[q] = batch.sliding[b];
          c.ft[q] = Vec3(batch.ftx[b], batch.fty[b], batch.ftz[b]);
          c.normal[q] = Vec3(batch.nx[b], batch.ny[b], batch.nz[b]);
          if constexpr (Rotation) {
            c.torque_i[q] = Vec3(batch.tix[b], batch.tiy[b], batch.tiz[b]);
            c.torque_j[q] = Vec3(batch.tjx[b], batch.tjy[b], batch.tjz[b]);
          }
        } else {
          c.sliding[q] = 0;
          if constexpr (Rotation) {
            c.torque_i[q].setZero();
            c.torque_j[q].setZero();
          }
        }
        c.force[q] = force;
        // The full pass skips fn <= 0 (a touching pair whose force rounds to zero).
        if constexpr (Stress)
          if (!(batch.fn[b] <= 0)) add_pair_stress(*stress, force, d, d, batch.kn[b]);
      }
      // The batch's crossing pairs, for a later thread's gather (none at one thread).
      if (any_crossing)
        n_crossing = list_crossing<Rotation>(c, cuts, touching_q.data() + k0, batch.fn, k1 - k0, q_begin, n_crossing, chunk);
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

// Stress: also form this step's Love–Weber block sums (core/pair_stress.hpp) for the
// stress servo, so that it needs no second pass over the pairs. The pairs are walked in
// reduction blocks for that reason; each thread runs whole blocks, so the sums are the
// same for any thread count.
template <bool Friction, bool Rotation, bool Stress, bool SpringRotates>
void pair_kernel(World& w, const std::vector<hertz_mindlin::PairConstants>& table, parallel::RunBalance& balance,
                 KernelStress* ks) {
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
    kernel_blocks<Friction, Rotation, Stress, SpringRotates>(w, table, ks, b0, b1, track_overlap);
  });
  c.touching_stamp.set(w.step, n_pairs);
  c.crossing_stamp.set(w.step, n_pairs);
  if (track_overlap)
    ko.stamp.set(w.step, n_pairs);
  else
    ko.stamp.clear();
  if constexpr (Stress) ks->stamp.set(w.step, n_pairs);
}

template <bool Friction, bool Rotation, bool SpringRotates>
void pair_kernel_for(World& w, const std::vector<hertz_mindlin::PairConstants>& table,
                     parallel::RunBalance& balance, KernelStress* sums) {
  if (sums) sums->stamp.clear();
  // Clump members' carried branches move before the servo reads the sums: full pass then.
  if (sums && !w.has_clumps())
    pair_kernel<Friction, Rotation, true, SpringRotates>(w, table, balance, sums);
  else
    pair_kernel<Friction, Rotation, false, SpringRotates>(w, table, balance, nullptr);
}

}  // namespace

std::vector<hertz_mindlin::PairConstants> ContactForces::pair_table(const World& w) {
  const auto& mats = w.table.materials;
  std::vector<hertz_mindlin::PairConstants> t(mats.size() * mats.size());
  for (std::size_t a = 0; a < mats.size(); ++a)
    for (std::size_t b = 0; b < mats.size(); ++b) t[a * mats.size() + b] = hertz_mindlin::combine(mats[a], mats[b]);
  return t;
}

void ContactForces::setup(World& w) { table_ = pair_table(w); }

void ContactForces::evaluate_pairs(World& w, const ContactLaw& law,
                                   const std::vector<hertz_mindlin::PairConstants>& table,
                                   parallel::RunBalance& balance, KernelStress* sums) {
  const bool friction = law.friction, rotation = w.particles.has_rotation(), spring_rotates = law.spring_rotates;
  if (w.ledger.active && friction) {
    w.ledger.friction_loss.resize(w.pairs.size(), 0.0);
    w.ledger.pair_spring_change.resize(w.pairs.size(), 0.0);
  }
  // The spring's frame matters only with friction (no spring otherwise).
  if (friction && rotation && spring_rotates)
    pair_kernel_for<true, true, true>(w, table, balance, sums);
  else if (friction && rotation)
    pair_kernel_for<true, true, false>(w, table, balance, sums);
  else if (friction && spring_rotates)
    pair_kernel_for<true, false, true>(w, table, balance, sums);
  else if (friction)
    pair_kernel_for<true, false, false>(w, table, balance, sums);
  else if (rotation)
    pair_kernel_for<false, true, true>(w, table, balance, sums);
  else
    pair_kernel_for<false, false, true>(w, table, balance, sums);
}

void ContactForces::evaluate(World& w, const ContactLaw& law, const std::vector<hertz_mindlin::PairConstants>& table,
                             KernelStress* sums) {
  parallel::RunBalance even;
  evaluate_pairs(w, law, table, even, sums);
  gather_pair_forces(w);
}

ContactLaw contact_law_of(const Pipeline& pipeline) {
  const auto* contacts = dynamic_cast<const ContactForces*>(pipeline.find("contact_forces"));
  return contacts ? contacts->law() : ContactLaw{};
}

void ContactForces::run(World& w) {
  evaluate_pairs(w, law_, table_, pair_balance_, forms_stress_sums_ ? &stress_sums_ : nullptr);
}

}  // namespace hydem
