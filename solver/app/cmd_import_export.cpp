// `hydem import`: plain x y z r text -> state file (overlap check included);
// `hydem export`: state file -> text.
#include <algorithm>
#include <cstdio>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/guards.hpp"
#include "core/spatial_order.hpp"
#include "io/atomic_output.hpp"
#include "io/state_file.hpp"
#include "io/xyzr_text.hpp"
#include "protocols/simulation.hpp"

namespace hydem::app {
namespace {

// Largest overlap relative to the smaller radius, found with a zero-skin pair search.
void check_overlaps(World& w, const std::string& file, double tolerance) {
  w.neighbors.skin = 0;
  w.neighbors.rebuild(w.particles, w.cell, w.pairs, false);
  double worst = 0;
  std::size_t wi = 0, wj = 0;
  const Particles& p = w.particles;
  for (std::size_t q = 0; q < w.pairs.size(); ++q) {
    const Index i = w.pairs.i[q], j = w.pairs.j[q];
    const Vec3 d = branch_of_slot(w, q);
    const double ov = overlap_ratio(p.radius[i], p.radius[j], d);
    if (ov > worst) {
      worst = ov;
      wi = i;
      wj = j;
    }
  }
  if (worst > tolerance) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "spheres %zu and %zu overlap by %.3g of the smaller radius (allowed: [0, %.3g]; "
                  "see --overlap-tolerance)",
                  wi + 1, wj + 1, worst, tolerance);
    throw input_error(file, "sphere lines " + std::to_string(wi + 2) + " and " + std::to_string(wj + 2), msg);
  }
  // Leave no neighbor state behind: the scene that runs this file builds its own.
  w.pairs = Pairs();
  w.neighbors = NeighborList();
}

}  // namespace

std::function<int()> register_import(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "import a '# cell Lx Ly Lz' + 'x y z r' text packing into a state file");
  static std::string in, out, group = "sand";
  static double tolerance = 0.03;
  static bool overwrite = false, keep_order = false;
  cmd->add_option("input", in, "text packing")->required();
  cmd->add_flag("--keep-order", keep_order, "keep the file's sphere order (default: Morton order for cache locality)");
  cmd->add_option("--out", out, "state file to write (.h5)")->required();
  cmd->add_option("--group", group, "group name given to every sphere");
  cmd->add_option("--overlap-tolerance", tolerance, "largest allowed overlap / smaller radius")->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--overwrite", overwrite, "replace an existing output");
  return [] {
    refuse_overwrite(out, overwrite);
    const TextPacking tp = read_xyzr(in);
    World w;
    w.cell.H = tp.cell.asDiagonal();
    w.cell.H0 = w.cell.H;
    for (std::size_t k = 0; k < tp.x.size(); ++k) w.particles.add(tp.x[k], tp.radius[k], 0, 0);
    check_overlaps(w, in, tolerance);
    // Particle ids follow space (Morton order) unless asked otherwise.
    if (!keep_order) apply_order(w.particles, morton_order(w.particles, w.cell));
    Simulation s;
    s.world = std::move(w);
    s.meta.group_names = {group};
    s.meta.provenance.hydem_version = hydem_version();
    s.meta.provenance.command = command_line();
    s.meta.provenance.protocol = "import";
    save_state(out, s.world, s.meta);
    std::printf("imported %zu spheres from %s into %s (cell %.6g x %.6g x %.6g m)\n", tp.x.size(), in.c_str(),
                out.c_str(), tp.cell[0], tp.cell[1], tp.cell[2]);
    return 0;
  };
}

std::function<int()> register_export(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "export a state file as '# cell' + 'x y z r' text (rectangular cells)");
  static std::string in, out;
  static bool overwrite = false;
  cmd->add_option("input", in, "state file")->required();
  cmd->add_option("--out", out, "text file to write")->required();
  cmd->add_flag("--overwrite", overwrite, "replace an existing output");
  return [] {
    refuse_overwrite(out, overwrite);
    World w;
    load_state(in, w);
    const Mat3& H = w.cell.H;
    if (H(0, 1) != 0 || H(0, 2) != 0 || H(1, 0) != 0 || H(1, 2) != 0 || H(2, 0) != 0 || H(2, 1) != 0)
      throw input_error(in, "/cell/H", "the text format holds rectangular cells only");
    TextPacking tp;
    tp.cell = H.diagonal();
    const Mat3 Hinv = H.inverse();
    for (std::size_t k = 0; k < w.particles.size(); ++k) {
      Vec3 s = Hinv * w.particles.x[k];
      for (int a = 0; a < 3; ++a) s[a] -= std::floor(s[a]);
      tp.x.push_back(H * s);
      tp.radius.push_back(w.particles.radius[k]);
    }
    write_xyzr(out, tp);
    std::printf("exported %zu spheres to %s\n", tp.x.size(), out.c_str());
    return 0;
  };
}

}  // namespace hydem::app
