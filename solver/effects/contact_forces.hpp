// The contact law of every listed pair: geometry with periodic image shift -> Hertz normal
// force -> Mindlin tangential spring with Coulomb cap (when friction is declared) ->
// torques (when rotation is declared), run over the pairs by loops/touching_pair_kernel.hpp.
// Each pair writes only its own slot; particles then gather their slots in ascending
// order, in the stage force_gather (loops/force_gather.hpp) that runs after every
// force-phase pair loop.
#pragma once
#include <vector>

#include "core/pair_stress.hpp"
#include "core/run_balance.hpp"
#include "core/stage.hpp"
#include "laws/contact_law.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {

struct World;
class Pipeline;

class ContactForces final : public Stage {
 public:
  std::string name() const override { return "contact_forces"; }
  Phase phase() const override { return Phase::force; }
  void setup(World& w) override;
  void run(World& w) override;  // the pair loop

  // The declared law (assembly sets it from coulomb_friction).
  void set_law(const ContactLaw& law) { law_ = law; }
  const ContactLaw& law() const { return law_; }

  // This step's Love–Weber block sums, formed on the way through the pairs once a reader
  // (the stress servo, wired at assembly) has asked for them.
  void request_stress_sums() { forms_stress_sums_ = true; }
  bool forms_stress_sums() const { return forms_stress_sums_; }
  const KernelStress& stress_sums() const { return stress_sums_; }

  // Exposed for tests: evaluate all pairs and gather; the block sums into *sums when given.
  static void evaluate(World& w, const ContactLaw& law, const std::vector<hertz_mindlin::PairConstants>& table,
                       KernelStress* sums = nullptr);
  // The pair loop alone: every pair's slot, no gather; its runs cut by balance.
  static void evaluate_pairs(World& w, const ContactLaw& law, const std::vector<hertz_mindlin::PairConstants>& table,
                             parallel::RunBalance& balance, KernelStress* sums = nullptr);
  static std::vector<hertz_mindlin::PairConstants> pair_table(const World& w);

 private:
  ContactLaw law_;
  std::vector<hertz_mindlin::PairConstants> table_;
  parallel::RunBalance pair_balance_;  // the pair loop's cut, learnt from its runs' times
  bool forms_stress_sums_ = false;
  KernelStress stress_sums_;
};

// The contact law of an assembled pipeline (frictionless when it has no contact_forces).
ContactLaw contact_law_of(const Pipeline& pipeline);

}  // namespace hydem
