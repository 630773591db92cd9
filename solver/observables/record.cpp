#include "observables/record.hpp"

#include <cmath>

#include "core/world.hpp"
#include "observables/sample_state.hpp"
#include "observables/stress.hpp"

namespace hydem {

std::vector<std::string> record_columns(const World& w) {
  std::vector<std::string> cols = {
      "step", "time", "eps_a", "eps_v", "eps_x", "eps_y", "eps_z", "sigma_xx", "sigma_yy", "sigma_zz",
      "q", "p", "stress_ratio", "phi_mob_deg", "porosity", "coordination", "sliding_fraction",
      "kinetic_energy", "unbalanced_force", "neighbor_builds", "z_sand_sand", "z_sand_hydrate", "hydrates_loaded"};
  if (w.ledger.active) {
    for (const char* c : {"boundary_work", "elastic_energy", "ledger_kinetic_energy", "friction_dissipation",
                          "damping_dissipation", "spring_change", "ledger_residual"})
      cols.push_back(c);
    if (w.ledger.books_viscous) cols.push_back("viscous_dissipation");
    for (const auto& part : ledger_part_names) cols.push_back("kinetic_" + part);
    for (const auto& part : ledger_part_names) cols.push_back("damping_" + part);
  }
  return cols;
}

std::vector<double> record_values(const World& w) {
  const StressState st = love_weber_stress(w);
  const double sx = st.sigma(0, 0), sy = st.sigma(1, 1), sz = st.sigma(2, 2);
  const double s3 = 0.5 * (sx + sy);
  const double q = sz - s3;
  const double p = (sz + 2.0 * s3) / 3.0;
  const double ratio = s3 != 0 ? sz / s3 : 0.0;
  const double phi = (sz + s3) > 0 ? std::asin(std::clamp(q / (sz + s3), -1.0, 1.0)) * 180.0 / M_PI : 0.0;
  const ContactCounts cc = count_contacts(w);
  const int sand = w.table.group_index("sand");
  const GroupContacts gc = group_contacts(w, w.table.group_index("sand"), w.table.group_index("hydrate"));
  const Vec3 e = w.cell.axis_strains();
  // Bodies: single spheres plus clumps (members of one clump never touch each other).
  std::size_t members = 0;
  for (auto c : w.clump_of) members += c >= 0;
  const double n = static_cast<double>(w.particles.size() - members + w.clumps.size());
  std::vector<double> row = {static_cast<double>(w.step),
          w.time,
          w.cell.axial_strain(),
          w.cell.volumetric_strain(),
          e[0],
          e[1],
          e[2],
          sx,
          sy,
          sz,
          q,
          p,
          ratio,
          phi,
          sand >= 0 ? porosity(w, {sand}) : porosity(w),
          n > 0 ? 2.0 * static_cast<double>(cc.contacts) / n : 0.0,
          cc.contacts ? static_cast<double>(cc.sliding) / static_cast<double>(cc.contacts) : 0.0,
          kinetic_energy(w),
          unbalanced_force_ratio(w),
          static_cast<double>(w.neighbors.stats.builds),
          gc.n_sand ? 2.0 * static_cast<double>(gc.sand_sand) / static_cast<double>(gc.n_sand) : 0.0,
          gc.n_sand ? static_cast<double>(gc.sand_hydrate) / static_cast<double>(gc.n_sand) : 0.0,
          static_cast<double>(gc.hydrates_loaded)};
  if (w.ledger.active) {
    const EnergyLedger& L = w.ledger;
    for (double v : {L.boundary_work, L.elastic, L.kinetic, L.friction_dissipation, L.damping_dissipation, L.spring_change, L.residual})
      row.push_back(v);
    if (L.books_viscous) row.push_back(L.viscous_dissipation);
    row.insert(row.end(), L.kinetic_split.begin(), L.kinetic_split.end());
    row.insert(row.end(), L.damping_split.begin(), L.damping_split.end());
  }
  return row;
}

}  // namespace hydem
