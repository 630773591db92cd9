// The triaxial protocol (SPEC "Triaxial test"): L_zz = -strain_rate (axial compression),
// L_xx and L_yy driven by the stress servo holding sigma_xx = sigma_yy = sigma3, no shear.
// Strains are measured from the state at the start (H0 = H). Records every
// `record_every` of axial strain; checkpoints every `checkpoint_every` so a killed run
// resumes (`resume`) and reproduces the uninterrupted CSV rows exactly.
#pragma once
#include "core/guards.hpp"
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hydem {

struct TriaxialSettings {
  double sigma3 = 1.0e6;          // [Pa]
  double strain_rate = 10.0;      // [1/s], axial
  double end_strain = 0.15;       // axial strain to stop at
  double record_every = 0.001;    // axial strain between records
  double checkpoint_every = 0.01; // axial strain between checkpoints
  double servo_rate_factor = 10;  // lateral servo may strain up to this x strain_rate
  // > 0: stop once the axial strain is this far past the record of highest q so far (for
  // runs that only feed peak states); 0: run to end_strain.
  double stop_after_peak = 0;
};

struct TriaxialFiles {
  std::string scene, input, output, series;
  std::string checkpoint() const { return output + ".checkpoint.h5"; }
};

struct TriaxialSummary {
  double inertial_number = 0;
  double wall_seconds = 0;
  double cpu_seconds = 0;  // CPU time of the process over the same span (all threads)
  std::uint64_t steps = 0;
  double dt = 0;                 // the first step's
  double dt_min = 0, dt_max = 0;  // over this invocation's steps (differ under the stiffness step)
  bool interrupted = false;
  bool stopped_after_peak = false;  // ended stop_after_peak past its peak, before end_strain
  double peak_q = 0, peak_strain = 0;  // the record of highest q [Pa] and its axial strain
  bool resumed = false;
  // Earlier sittings of a resumed run, up to the checkpoint it resumed from.
  int sittings = 1;
  double earlier_wall_seconds = 0, earlier_cpu_seconds = 0;
  // Cost of this invocation (a resumed run counts only its own part).
  std::size_t particles = 0;
  std::vector<std::pair<std::string, double>> stage_seconds;  // pipeline order
  DeepestOverlap deepest_overlap;  // deepest seen by the watchdog in this invocation
  double max_overlap = 0;          // the watchdog's limit
};

// Writes the cost of a run as CSV (stage, seconds, share) plus totals; kept apart from
// the state and series so those stay bit-reproducible.
void write_timing_csv(const std::string& path, const TriaxialSummary& r, int threads);

TriaxialSummary run_triaxial(const TriaxialFiles& files, const std::vector<std::string>& overrides,
                             const TriaxialSettings& s, bool resume, bool quiet, const std::string& command);

// Columns of the triaxial series (record columns + the protocol's own).
struct World;
std::vector<std::string> triaxial_columns(const World& w);

}  // namespace hydem
