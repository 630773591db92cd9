// The packing protocol (SPEC "Sand sample"): N spheres with diameters uniform in
// [d_min, d_max] placed randomly without overlap at high porosity in a periodic cube,
// compacted isotropically by homogeneous cell strain under a stress servo to sigma_iso.
// The target porosity is reached by a bracketing search over the friction used during
// compaction (each trial compacts the same initial gas); friction is then restored and
// the sample re-equilibrated at sigma_iso.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "protocols/equilibrium.hpp"
#include "protocols/simulation.hpp"
#include "protocols/stage_runner.hpp"

namespace hydem {

struct PackingSettings {
  std::size_t count = 1300;
  double d_min = 0.15e-3, d_max = 0.25e-3;  // [m]
  std::uint64_t seed = 1;
  double initial_porosity = 0.7;             // of the random gas
  double clump_fraction = 0;                 // fraction of spheres paired into two-sphere clumps
  double stress = 1.0e6;                     // sigma_iso [Pa]
  bool has_target = false;
  double target_porosity = 0.42;
  double porosity_tolerance = 0.005;         // accepted band, after re-equilibration
  double trial_tolerance = 0.0025;           // a compaction trial is accepted within this
  double friction_min = 0.0;                 // search bracket for the compaction friction
  double friction_max = -1;                  // default: the sand material's friction
  int max_trials = 14;
  EquilibriumRule trial_rule{0.005, 1e-2, 3};
  EquilibriumRule final_rule{0.005, 1e-3, 3};
  StageLimits limits;
};

struct PackingTrial {
  int index = 0;
  double friction = 0;
  double porosity = 0;  // after compaction at this friction
  std::uint64_t steps = 0;
  bool converged = false;
};

struct PackingResult {
  Simulation sim;                   // final state, friction restored
  double porosity = 0;              // final, after re-equilibration
  double compaction_friction = 0;
  std::vector<PackingTrial> trials;
  std::uint64_t final_steps = 0;
  EquilibriumCheck final_check;
};

// Row sink for the compaction path: (trial index or -1 for the final stage, friction, world).
using PackingRecordFn = std::function<void(int trial, double friction, const World&)>;

// `scene_path` declares the compaction physics (servo on x, y, z; its targets and the
// sand friction are set by this protocol). Throws bad_input when the target porosity
// is outside what friction alone reaches, with the measured limits.
PackingResult run_packing(const std::string& scene_path, const std::vector<std::string>& overrides,
                          const PackingSettings& s, const PackingRecordFn& record, bool quiet);

// The random gas before compaction (Morton-ordered, group "sand").
World random_sand_gas(const PackingSettings& s, int sand_group);

}  // namespace hydem
