// The standard record of a run (one CSV row): strains from the cell, stress, porosity,
// coordination, sliding fraction, energy, unbalanced force. Protocols add their own
// columns after these.
#pragma once
#include <string>
#include <vector>

namespace hydem {

struct World;

// The energy-ledger columns follow when the scene declares the energy_ledger effect.
std::vector<std::string> record_columns(const World& w);
std::vector<double> record_values(const World& w);

}  // namespace hydem
