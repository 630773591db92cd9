#include "io/xyzr_text.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_output.hpp"

namespace hydem {
namespace {

bool parse_doubles(const std::string& line, double* out, int count, bool& nonfinite) {
  std::istringstream s(line);
  std::string tok;
  nonfinite = false;
  for (int k = 0; k < count; ++k) {
    if (!(s >> tok)) return false;
    try {
      std::size_t pos = 0;
      out[k] = std::stod(tok, &pos);
      if (pos != tok.size()) return false;
    } catch (const std::out_of_range&) {
      nonfinite = true;
      return true;
    } catch (const std::logic_error&) {
      return false;
    }
    if (!std::isfinite(out[k])) nonfinite = true;
  }
  return !(s >> tok);  // no trailing fields
}

}  // namespace

TextPacking read_xyzr(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw io_error(path, "cannot open packing file");
  TextPacking p;
  std::string line;
  std::size_t ln = 0;
  bool have_cell = false;
  while (std::getline(in, line)) {
    ++ln;
    const auto where = "line " + std::to_string(ln);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      std::istringstream s(line.substr(first + 1));
      std::string word;
      s >> word;
      if (word == "cell") {
        std::string rest;
        std::getline(s, rest);
        double c[3];
        bool nonfinite = false;
        if (!parse_doubles(rest, c, 3, nonfinite) || nonfinite || c[0] <= 0 || c[1] <= 0 || c[2] <= 0)
          throw input_error(path, where, "cell line must be '# cell Lx Ly Lz' with three positive lengths in m");
        p.cell = Vec3(c[0], c[1], c[2]);
        have_cell = true;
      }
      continue;
    }
    double v[4];
    bool nonfinite = false;
    if (!parse_doubles(line, v, 4, nonfinite))
      throw input_error(path, where, "expected four numbers 'x y z r', got '" + line + "'");
    if (nonfinite) throw input_error(path, where, "non-finite value (NaN or inf) in '" + line + "'");
    if (v[3] <= 0) throw input_error(path, where, "radius must be positive (allowed: (0, inf) m)");
    p.x.emplace_back(v[0], v[1], v[2]);
    p.radius.push_back(v[3]);
  }
  if (!have_cell) throw input_error(path, "line 1", "missing '# cell Lx Ly Lz' header");
  if (p.x.empty()) throw input_error(path, "", "no spheres");
  return p;
}

void write_xyzr(const std::string& path, const TextPacking& p) {
  check_writable(path);
  const std::string tmp = temporary_name(path);
  {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw io_error(path, "cannot write packing file");
    bool ok = std::fprintf(f, "# cell %.17g %.17g %.17g\n", p.cell[0], p.cell[1], p.cell[2]) > 0;
    for (std::size_t k = 0; k < p.x.size() && ok; ++k)
      ok = std::fprintf(f, "%.17g %.17g %.17g %.17g\n", p.x[k][0], p.x[k][1], p.x[k][2], p.radius[k]) > 0;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
      std::remove(tmp.c_str());
      throw io_error(path, "write failed (disk full?)");
    }
  }
  commit_output(tmp, path);
}

}  // namespace hydem
