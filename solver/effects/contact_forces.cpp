#include "effects/contact_forces.hpp"

#include <vector>

#include "core/clump_store.hpp"
#include "core/pipeline.hpp"
#include "core/world.hpp"
#include "laws/contact_batch.hpp"
#include "loops/force_gather.hpp"
#include "loops/touching_pair_kernel.hpp"

namespace hydem {
namespace {

// The Hertz normal force, and with Friction the Mindlin spring with its Coulomb cap, as
// loops::run_touching_pair_kernel runs a law: each touching pair's inputs loaded into
// a batch, the batch evaluated (laws/contact_batch.hpp), its results stored to the pair.
// Rotation adds the spins' part of the slip and the torques; SpringRotates carries the
// spring by rotation (else by projection).
template <bool Friction, bool Rotation, bool SpringRotates>
class HertzMindlinLaw {
 public:
  using Batch = ContactBatch;
  using Table = std::vector<hertz_mindlin::PairConstants>;
  static constexpr bool reads_motion = Friction;
  static constexpr bool reads_spin = Friction && Rotation;
  static constexpr bool has_torques = Rotation;

  HertzMindlinLaw(World& w, const Table& table)
      : p_(w.particles),
        c_(w.pairs),
        table_(table),
        L_(w.cell.L),
        dt_(w.dt),
        n_mat_(w.table.materials.size()),
        loss_(w.ledger.active && Friction ? w.ledger.friction_loss.data() : nullptr),
        spring_(w.ledger.active && Friction ? w.ledger.pair_spring_change.data() : nullptr),
        carriers_(w.carriers()) {}

  // A contact that opened drops its spring energy (energy ledger).
  void open(std::size_t q, Index i, Index j) {
    if constexpr (Friction)
      if (spring_ && c_.kn[q] > 0)
        spring_[q] = -hertz_mindlin::tangential_energy_from_kn(constants(i, j), c_.ft[q].squaredNorm(), c_.kn[q]);
  }

  void load(Batch& batch, std::size_t b, std::size_t q, Index i, Index j, const Vec3& d) const {
    const auto& pc = constants(i, j);
    ContactBatch::put(batch.dx, batch.dy, batch.dz, b, d.x(), d.y(), d.z());
    batch.ri[b] = p_.radius[i];
    batch.rj[b] = p_.radius[j];
    batch.e_star[b] = pc.e_star;
    batch.g_star[b] = pc.g_star;
    batch.mu[b] = pc.friction;
    if constexpr (Friction) {
      // Velocity of j relative to i at the contact point, affine part of the image
      // pair included (of the clump centres for clump members).
      const Vec3 v = p_.v[j] - p_.v[i] + L_ * carried_branch(d, i, j, carriers_.clump_of, carriers_.arm);
      ContactBatch::put(batch.vx, batch.vy, batch.vz, b, v.x(), v.y(), v.z());
      const Vec3& ft = c_.ft[q];
      const Vec3& n_old = c_.normal[q];
      ContactBatch::put(batch.ftx, batch.fty, batch.ftz, b, ft.x(), ft.y(), ft.z());
      ContactBatch::put(batch.nx, batch.ny, batch.nz, b, n_old.x(), n_old.y(), n_old.z());
      if constexpr (Rotation) {
        const Vec3& wi = p_.omega[i];
        const Vec3& wj = p_.omega[j];
        ContactBatch::put(batch.wix, batch.wiy, batch.wiz, b, wi.x(), wi.y(), wi.z());
        ContactBatch::put(batch.wjx, batch.wjy, batch.wjz, b, wj.x(), wj.y(), wj.z());
      }
    }
  }

  void evaluate(Batch& batch) const { evaluate_contact_batch<Friction, Rotation, SpringRotates>(batch, dt_); }

  loops::StoredPair store(const Batch& batch, std::size_t b, std::size_t q) {
    const double kn_old = c_.kn[q];
    c_.fn[q] = batch.fn[b];
    c_.kn[q] = batch.kn[b];
    const Vec3 force(batch.fx[b], batch.fy[b], batch.fz[b]);
    if constexpr (Friction) {
      if (spring_) {  // spring energy before this step's increment minus last step's
        const auto& pc = constants(c_.i[q], c_.j[q]);
        spring_[q] = hertz_mindlin::tangential_energy(batch.carried2[b], batch.kt[b]) -
                     (kn_old > 0 ? hertz_mindlin::tangential_energy_from_kn(pc, c_.ft[q].squaredNorm(), kn_old) : 0.0);
      }
      if (loss_ && batch.sliding[b]) loss_[q] = batch.loss[b];  // energy ledger: work lost to sliding
      c_.sliding[q] = batch.sliding[b];
      c_.ft[q] = Vec3(batch.ftx[b], batch.fty[b], batch.ftz[b]);
      c_.normal[q] = Vec3(batch.nx[b], batch.ny[b], batch.nz[b]);
      if constexpr (Rotation) {
        c_.torque_i[q] = Vec3(batch.tix[b], batch.tiy[b], batch.tiz[b]);
        c_.torque_j[q] = Vec3(batch.tjx[b], batch.tjy[b], batch.tjz[b]);
      }
    } else {
      c_.sliding[q] = 0;
      if constexpr (Rotation) {
        c_.torque_i[q].setZero();
        c_.torque_j[q].setZero();
      }
    }
    return {batch.fn[b], batch.kn[b], force};
  }

 private:
  const hertz_mindlin::PairConstants& constants(Index i, Index j) const {
    return table_[p_.material[i] * n_mat_ + p_.material[j]];
  }

  // The thread's own copies of the constants; references only into the world and the
  // stage, never into the calling thread's frame (loops/touching_pair_kernel.hpp).
  const Particles& p_;
  Pairs& c_;
  const Table& table_;
  const Mat3 L_;
  const double dt_;
  const std::size_t n_mat_;
  double* const loss_;
  double* const spring_;
  const World::Carriers carriers_;
};

template <bool Friction, bool Rotation, bool SpringRotates>
void run_law(World& w, const std::vector<hertz_mindlin::PairConstants>& table, parallel::RunBalance& balance,
             KernelStress* sums) {
  loops::run_touching_pair_kernel<HertzMindlinLaw<Friction, Rotation, SpringRotates>>(w, table, balance, sums);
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
    run_law<true, true, true>(w, table, balance, sums);
  else if (friction && rotation)
    run_law<true, true, false>(w, table, balance, sums);
  else if (friction && spring_rotates)
    run_law<true, false, true>(w, table, balance, sums);
  else if (friction)
    run_law<true, false, false>(w, table, balance, sums);
  else if (rotation)
    run_law<false, true, true>(w, table, balance, sums);
  else
    run_law<false, false, true>(w, table, balance, sums);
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
