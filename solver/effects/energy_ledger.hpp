// The `energy_ledger` effect: one stage at the end of the step that books the step's
// boundary work, dissipation and stored energy (core/energy_books.hpp). Declared only
// by scenes that ask for it: the contact kernel and damping then also record their losses.
#pragma once
#include <vector>

#include "core/stage.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {

class EnergyAccounting final : public Stage {
 public:
  std::string name() const override { return "energy_ledger"; }
  Phase phase() const override { return Phase::cell; }
  void setup(World& w) override;
  void run(World& w) override;

  // Whether the pairs hold tangential springs (coulomb_friction; assembly sets it).
  void set_friction(bool friction) { friction_ = friction; }

 private:
  bool friction_ = false;
  std::vector<hertz_mindlin::PairConstants> table_;
};

// Elastic energy stored in the touching pairs (Hertz normal, and the Mindlin tangential
// springs when friction is declared) [J].
double contact_elastic_energy(const World& w, bool friction, const std::vector<hertz_mindlin::PairConstants>& table);

}  // namespace hydem
