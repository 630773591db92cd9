#include "scene/effect_registry.hpp"

#include <limits>

#include "core/error.hpp"
#include "core/world.hpp"
#include "effects/cell_deformation.hpp"
#include "effects/clumps.hpp"
#include "effects/contact_damping.hpp"
#include "effects/contact_forces.hpp"
#include "effects/energy_ledger.hpp"
#include "loops/force_gather.hpp"
#include "effects/local_damping.hpp"
#include "effects/neighbor_list.hpp"
#include "effects/rolling_resistance.hpp"
#include "effects/rotation.hpp"
#include "effects/rotation_lock.hpp"
#include "effects/servo_control.hpp"
#include "stepping/stiffness_time_step.hpp"
#include "effects/translation.hpp"
#include "scene/scene.hpp"

namespace hydem {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::unique_ptr<Stage> make_mass_scaling(Params& p, World& w, ContactLaw&) {
  // Keys are material names; values the factor on inertial mass (>= 1).
  for (const auto& key : p.keys()) {
    const int m = w.table.material_index(key);
    if (m < 0) throw input_error(p.file(), p.key_path(key), "not a material of this scene");
    w.table.materials[m].mass_scale = p.number(key, 1.0, 1.0, 1e12);
  }
  return nullptr;
}

std::unique_ptr<Stage> make_servo(Params& p, World&, ContactLaw&) {
  ServoSettings s;
  Params st = p.child("stress");
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (st.has(axes[k])) {
      s.controlled[k] = true;
      s.target[k] = st.number(axes[k], 0, 0, inf, true);
    }
  st.finish();
  if (!s.controlled[0] && !s.controlled[1] && !s.controlled[2])
    throw input_error(p.file(), p.key_path("stress"), "give a target for at least one of x, y, z (allowed: (0, inf) Pa)");
  s.gain = p.number("gain", s.gain, 0, 1, true);
  s.max_strain_rate = p.number("max_strain_rate", s.max_strain_rate, 0, inf, true);
  return std::make_unique<ServoControl>(s);
}

std::unique_ptr<Stage> make_rolling_resistance(Params& p, World& w, ContactLaw&) {
  // Every material's coefficient, so that no contact's is left to a silent default.
  RollingSettings s;
  Params mu = p.child("coefficient");
  for (const auto& key : mu.keys())
    if (w.table.material_index(key) < 0) throw input_error(p.file(), mu.key_path(key), "not a material of this scene");
  for (const auto& m : w.table.materials) {
    if (!mu.has(m.name))
      throw input_error(p.file(), mu.key_path(m.name), "give the rolling friction coefficient of every material (allowed: [0, 1])");
    s.coefficient.push_back(mu.number(m.name, 0, 0, 1));
  }
  mu.finish();
  s.damping_ratio = p.number("damping_ratio", 0, 0, 1);
  s.shear_stiffness = p.text("stiffness", "normal", {"normal", "shear"}) == "shear";
  return std::make_unique<RollingResistance>(s);
}

std::unique_ptr<Stage> make_contact_damping(Params& p, World&, ContactLaw& law) {
  const double zeta = p.required_number("damping_ratio", 0, 1, true, false);
  // coulomb_friction's row comes first, so law.friction is already what the scene declares.
  const bool tangential = p.flag("tangential", law.friction);
  if (tangential && !law.friction)
    throw input_error(p.file(), p.key_path("tangential"),
                      "a tangential dashpot needs coulomb_friction (declare it, or set tangential: false)");
  law.dashpot_ratio = zeta;
  law.dashpot_tangential = tangential;
  return std::make_unique<ContactDamping>(zeta, tangential);
}

std::unique_ptr<Stage> make_cell_deformation(Params& p, World&, ContactLaw&) {
  const auto m = p.matrix("velocity_gradient", 3, 3);
  Mat3 L = Mat3::Zero();
  for (std::size_t r = 0; r < m.size(); ++r)
    for (int c = 0; c < 3; ++c) L(r, c) = m[r][c];
  return std::make_unique<CellDeformation>(L, !m.empty());
}

}  // namespace

const std::vector<EffectRow>& effect_table() {
  static const std::vector<EffectRow> rows = {
      {"neighbor_list", "neighbor", {}, "pair store, incidence list, reference positions",
       "Verlet list with per-size-class grids; skin = skin * smallest radius",
       [](Params& p, World&, ContactLaw&) { return std::make_unique<NeighborUpdate>(p.number("skin", 0.5, 0, 10, true)); }},
      {"contact_forces", "force", {"neighbor_list"}, "per-pair force, branch, normal force, stiffness",
       "Hertz normal contact (and the Mindlin tangential spring when coulomb_friction is declared); each "
       "particle's sum of its pairs' forces and torques runs after every pair loop, as stage force_gather",
       [](Params&, World&, ContactLaw&) { return std::make_unique<ContactForces>(); }},
      {"coulomb_friction", "setup", {"contact_forces"}, "per-pair tangential force and normal history",
       "Mindlin tangential spring capped at mu F_n (mu = min of the two materials); spring_frame: rotate "
       "(rigid rotation with the contact plane and twist, default) or project (onto the new plane, magnitude kept)",
       [](Params& p, World&, ContactLaw& law) {
         law.friction = true;
         law.spring_rotates = p.text("spring_frame", "rotate", {"rotate", "project"}) == "rotate";
         return std::unique_ptr<Stage>();
       }},
      {"contact_damping", "force", {"contact_forces", "translation"}, "per-pair viscous loss (with energy_ledger)",
       "viscous normal and tangential dashpots, c = 2 damping_ratio sqrt(m* k) with k the contact's k_n, k_t "
       "(damping_ratio in (0, 1]); normal force never attractive; tangential (default: when coulomb_friction is "
       "declared) only while the spring sticks, within mu F_n; needs timestep.method stiffness (or fixed)",
       make_contact_damping},
      {"rolling_resistance", "force", {"coulomb_friction", "rotation"}, "per-pair rolling spring (moment, stiffness)",
       "EPSD rolling spring, moment capped at mu_r R* F_n (mu_r: the smaller of the two materials'): coefficient "
       "{material: mu_r} for every material; stiffness: normal (k_r = 2.25 k_n mu_r^2 R*^2, default) or shear "
       "(k_t R*^2); damping_ratio of the optional viscous part (default 0)",
       make_rolling_resistance},
      {"mass_scaling", "setup", {"translation"}, "nothing (scales inverse inertial mass per material)",
       "inertial mass x factor per material, e.g. {hydrate: 100}; reported, never silent", make_mass_scaling},
      {"local_damping", "post_force", {"translation"}, "nothing",
       "Cundall local damping, coefficient in [0, 1); acts_on: translation_and_rotation (default) or "
       "translation (torques left alone)",
       [](Params& p, World&, ContactLaw&) {
         const double c = p.number("coefficient", 0.7, 0, 1, false, true);
         const bool rotation = p.text("acts_on", "translation_and_rotation",
                                      {"translation_and_rotation", "translation"}) == "translation_and_rotation";
         return std::make_unique<LocalDamping>(c, rotation);
       }},
      {"clumps", "integrate", {"translation", "rotation"}, "per-clump centre, momenta, orientation, inverse masses; per-particle body offsets",
       "rigid multi-sphere bodies: gather member forces, rigid-body leapfrog, place members",
       [](Params&, World&, ContactLaw&) { return std::make_unique<ClumpDynamics>(); }},
      {"translation", "integrate", {}, "nothing", "leapfrog translation of the fluctuating motion",
       [](Params&, World&, ContactLaw&) { return std::make_unique<Translation>(); }},
      {"rotation", "integrate", {"contact_forces"}, "angular velocity, torque, inertia; per-pair torques",
       "leapfrog rotation of spheres; enables contact torques",
       [](Params&, World&, ContactLaw&) { return std::make_unique<Rotation>(); }},
      {"rotation_lock", "integrate", {"rotation"}, "list of locked particle ids",
       "spheres of the listed groups translate only (omega = 0 every step): groups [names]",
       [](Params& p, World&, ContactLaw&) {
         auto groups = p.texts("groups");
         if (groups.empty())
           throw input_error(p.file(), p.key_path("groups"), "name at least one group to lock, e.g. [hydrate]");
         return std::make_unique<RotationLock>(std::move(groups));
       }},
      {"servo_control", "cell", {"cell_deformation"}, "nothing",
       "stress servo on diagonal L: stress {x, y, z} targets [Pa], gain, max_strain_rate [1/s]", make_servo},
      {"cell_deformation", "cell", {}, "nothing",
       "homogeneous deformation H <- exp(L dt) H; optional initial velocity_gradient (3x3, 1/s)",
       make_cell_deformation},
      {"energy_ledger", "cell", {"contact_forces", "translation", "cell_deformation"},
       "per-pair sliding loss, per-particle damping force and torque",
       "books boundary work, elastic and kinetic energy, friction and damping dissipation (series columns)",
       [](Params&, World&, ContactLaw&) { return std::make_unique<EnergyAccounting>(); }},
  };
  return rows;
}

const EffectRow* find_effect(const std::string& name) {
  for (const auto& r : effect_table())
    if (name == r.name) return &r;
  return nullptr;
}

Pipeline assemble(const Scene& scene, World& w, const AssembleOptions& opt) {
  for (const auto& decl : scene.effects) {
    const EffectRow* row = find_effect(decl.name);
    for (const char* req : row->requires_effects)
      if (!scene.declares(req))
        throw input_error(scene.file, "effects." + decl.name,
                          std::string("requires effect '") + req + "', which the scene does not declare");
  }
  if (!w.clumps.empty() && !scene.declares("clumps"))
    throw input_error(scene.file, "effects", "the state holds " + std::to_string(w.clumps.size()) +
                                                 " clumps: declare the clumps effect (or its members would move apart)");
  w.table = scene.table;
  w.ledger.active = false;
  w.ledger.books_viscous = false;
  for (std::size_t k = 0; k < w.particles.size(); ++k) {
    if (w.particles.group[k] >= w.table.groups.size())
      throw input_error(scene.file, "groups", "particle " + std::to_string(k) + " is in a group the scene does not define");
    w.particles.material[k] = static_cast<std::uint16_t>(w.table.groups[w.particles.group[k]].material);
  }

  Pipeline pipe;
  pipe.guards = scene.guards;
  ContactLaw law;  // what coulomb_friction declares; handed to the stages that need it below
  // Table order within a phase: the file's order never changes the step.
  for (const auto& row : effect_table()) {
    if (!scene.declares(row.name)) continue;
    YAML::Node node;
    for (const auto& d : scene.effects)
      if (d.name == row.name) node = d.params;
    Params params(node, scene.file, std::string("effects.") + row.name);
    auto stage = row.make(params, w, law);
    params.finish();
    if (stage) pipe.add(std::move(stage));
    else pipe.add_setup_effect(row.name);
  }

  // Every pair loop of the force phase adds to the pairs' slots; the particles then sum them.
  if (scene.declares("contact_forces")) pipe.add(std::make_unique<ForceGather>());
  if (auto* contacts = dynamic_cast<ContactForces*>(pipe.find("contact_forces"))) {
    contacts->set_law(law);
    // The kernel's stress sums hold its own forces: when a later pair loop adds to them
    // (contact dashpots), the servo sums the slots instead.
    bool later_loop_adds_force = false;
    for (const auto& name : pipe.stage_names())
      if (name != "contact_forces") later_loop_adds_force |= pipe.find(name)->pair_slot_writes().force;
    auto* servo = dynamic_cast<ServoControl*>(pipe.find("servo_control"));
    if (servo && !later_loop_adds_force) {
      contacts->request_stress_sums();
      servo->read_stress_sums(&contacts->stress_sums());
    }
    if (servo) servo->read_dashpots(dynamic_cast<const ContactDamping*>(pipe.find("contact_damping")));
  }
  if (auto* ledger = dynamic_cast<EnergyAccounting*>(pipe.find("energy_ledger"))) ledger->set_friction(law.friction);
  // Rigid bodies damp their gathered force and torque with the scene's local damping.
  if (auto* clumps = dynamic_cast<ClumpDynamics*>(pipe.find("clumps"))) {
    const auto* damping = dynamic_cast<const LocalDamping*>(pipe.find("local_damping"));
    clumps->set_local_damping(damping ? damping->coefficient() : 0.0, damping ? damping->damps_rotation() : true);
  }
  drop_undeclared_history(w.pairs, [&](const char* effect) { return scene.declares(effect); });
  if (scene.declares("rotation")) {
    if (!w.particles.has_rotation()) w.particles.allocate_rotation();
  } else {
    w.particles.release_rotation();
  }
  assign_masses(w);
  w.resumed = opt.resume;
  // Only the stiffness rule knows the contacts, and so how far the dashpots shrink the
  // stable step (a fixed step is the user's to choose).
  if (law.dashpot_ratio > 0 && scene.timestep.method == "rayleigh")
    throw input_error(scene.file, "timestep.method",
                      "contact_damping needs the time step that follows the contacts: use method: stiffness "
                      "(or fixed, with a step you have checked)");
  const bool stiffness_step = scene.timestep.method == "stiffness";
  const std::vector<const PairStiffnessSource*> stiffness_sources = pair_stiffness_sources(pipe);
  if (stiffness_step)  // last of the step
    pipe.add(std::make_unique<StiffnessTimeStep>(scene.timestep, law, stiffness_sources));
  if (!opt.resume) w.dt = choose_time_step(w, scene.timestep);
  pipe.setup(w);
  if (scene.declares("neighbor_list")) {
    if (w.particles.size() && !w.neighbors.built)
      rebuild_neighbors(w);
    else
      NeighborList::finish_pairs(w.particles.size(), w.pairs, w.particles.has_rotation());
  }
  // The first step's from the contacts the state has (a resumed run keeps its stored dt).
  if (stiffness_step && !opt.resume) w.dt = stiffness_time_step(w, law, stiffness_sources, scene.timestep);
  return pipe;
}

}  // namespace hydem
