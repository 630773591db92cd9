// HDF5 state file: everything needed to resume a run bit for bit, plus provenance.
// Schema in docs/formats.md. Files are written under a temporary name and renamed, so
// an interrupted write never leaves a half file under the final name.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/world.hpp"

namespace hydem {

inline constexpr std::int64_t state_format_version = 1;

struct Provenance {
  std::string hydem_version;
  std::string command;    // command line that produced the file
  std::string protocol;   // pack / seed / triaxial / run / import
  std::string scene;      // resolved scene YAML
  std::string pipeline;   // assembled pipeline
  std::int64_t seed = -1; // random seed used (-1: none)
  std::int64_t threads = 0;
};

// One seeded hydrate: its particle, the two sand grains it was placed between, its
// angle on their ring and the ring's critical friction tan(alpha).
struct HydrateRecord {
  Index particle = 0;
  Index parent_i = 0, parent_j = 0;
  double theta = 0;
  double tan_alpha = 0;
};

// Group names are stored so that a scene can map particles onto its own groups.
struct StateData {
  std::vector<std::string> group_names;
  Provenance provenance;
  // A protocol's own numbers needed to resume it (e.g. the next record strain), and its
  // settings so a resume can check they did not change. Stored as /protocol attributes.
  std::map<std::string, double> protocol;
  std::vector<HydrateRecord> hydrates;  // /hydrates, empty for clean sand
};

void save_state(const std::string& path, const World& w, const StateData& meta);

// Loads particles (group ids mapped through `scene_groups` by name when non-empty),
// cell, pairs with history, neighbor reference, clock. Masses/materials are set later
// by scene assembly.
StateData load_state(const std::string& path, World& w, const std::vector<std::string>& scene_groups = {});

// Writes `<path without .h5>.xmf` next to a state file so ParaView can open it.
void write_xdmf(const std::string& h5_path, std::size_t n_particles, bool with_omega);

}  // namespace hydem
