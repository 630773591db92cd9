// The `energy_ledger` effect: one stage at the end of the step that books the step's
// boundary work, dissipation and stored energy (core/energy_ledger.hpp). Declared only
// by scenes that ask for it: the contact kernel and damping then also record their losses.
#pragma once
#include <vector>

#include "core/stage.hpp"
#include "effects/hertz_mindlin.hpp"

namespace hydem {

class EnergyAccounting final : public Stage {
 public:
  std::string name() const override { return "energy_ledger"; }
  Phase phase() const override { return Phase::cell; }
  void setup(World& w) override;
  void run(World& w) override;

 private:
  std::vector<hertz_mindlin::PairConstants> table_;
};

// Elastic energy stored in the touching pairs (Hertz normal + Mindlin tangential) [J].
double contact_elastic_energy(const World& w, const std::vector<hertz_mindlin::PairConstants>& table);

}  // namespace hydem
