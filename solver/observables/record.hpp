// The standard record of a run (one CSV row): strains from the cell, stress, porosity,
// coordination, sliding fraction, energy, unbalanced force. Protocols add their own
// columns after these.
#pragma once
#include <string>
#include <vector>

namespace hydem {

struct World;

const std::vector<std::string>& record_columns();
std::vector<double> record_values(const World& w);

}  // namespace hydem
