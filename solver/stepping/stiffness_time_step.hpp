// The stiffness-based time step (timestep: {method: stiffness}), as YADE's
// GlobalStiffnessTimeStepper and PFC's automatic step do it: each particle's
// translational time sqrt(m / sum k_n) and rotational time sqrt(I / sum k_t l^2) over the
// contacts it has (l: contact point to centre), the smallest over the sample times the
// safety factor. For a particle held by immobile neighbours the central-difference limit
// is 2 x its time; for two free equal spheres sqrt(2) x. The contacts are evaluated from
// the current positions with the contact law's own functions, so the estimate depends on
// the state alone: the same bits for any thread count and after a resume.
// With contact dashpots (contact_damping) each time is multiplied by the dashpots'
// stability factor sqrt(1 + z^2) - z (laws/viscous_dashpot.hpp) at the particle's own
// damping ratio z = sum c / (2 sqrt(m sum k)) (spin: sum c_t l^2 / (2 sqrt(I sum k_t l^2))),
// which grows with its number of contacts and, for spin, by 1/sqrt(0.4) over the ratio
// the dashpots are declared with.
#pragma once
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "core/pair_stiffness.hpp"
#include "core/stage.hpp"
#include "core/time_step.hpp"
#include "laws/contact_law.hpp"

namespace hydem {

class Pipeline;

struct StiffnessTimes {
  static constexpr double none = std::numeric_limits<double>::infinity();
  double translational = none;  // min over particles of sqrt(m / sum k_n) [s]
  double rotational = none;     // min of sqrt(I / sum k_t l^2) [s]; none without friction and rotation
  std::size_t translational_particle = 0, rotational_particle = 0;  // who sets each (lowest index on ties)
  double smallest() const { return translational < rotational ? translational : rotational; }
};

// Mass and inertia are the inertial ones (mass scaling included); clump members count as
// the spheres they are, which a rigid body only makes heavier.
// law.friction: the pairs hold tangential springs (coulomb_friction), whose k_t l^2
// stiffens the spin; law.dashpot_ratio > 0: contact dashpots shrink the times.
// sources: the stages whose pair loops add springs beyond the law (rolling springs,
// bonds: Stage::pair_stiffness_source).
StiffnessTimes stiffness_times(const World& w, const ContactLaw& law,
                               const std::vector<const PairStiffnessSource*>& sources = {});
// The law and the sources of an assembled pipeline.
StiffnessTimes stiffness_times(const World& w, const Pipeline& pipeline);
std::vector<const PairStiffnessSource*> pair_stiffness_sources(const Pipeline& pipeline);

// safety x the estimate, never above max_rayleigh x the Rayleigh time.
double stiffness_time_step(const World& w, const ContactLaw& law, const std::vector<const PairStiffnessSource*>& sources,
                           const TimeStepSettings& s);

// Runs last in the step: from the positions the next step starts from, sets the dt it
// will use, after every `every` steps (by step number, so a resumed run recomputes on
// the same steps as an uninterrupted one; the dt in between is stored in the state).
class StiffnessTimeStep final : public Stage {
 public:
  StiffnessTimeStep(const TimeStepSettings& s, const ContactLaw& law, std::vector<const PairStiffnessSource*> sources)
      : settings_(s), law_(law), sources_(std::move(sources)) {}
  std::string name() const override { return "stiffness_time_step"; }
  Phase phase() const override { return Phase::cell; }
  void run(World& w) override;

 private:
  TimeStepSettings settings_;
  ContactLaw law_;
  std::vector<const PairStiffnessSource*> sources_;  // stages of the same pipeline
};

}  // namespace hydem
