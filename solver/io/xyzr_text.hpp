// Plain-text packings: first line "# cell Lx Ly Lz" (m), then one "x y z r" per line (m).
// This is the format of data/sand1300_loose.txt (written by YADE).
#pragma once
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hydem {

struct TextPacking {
  Vec3 cell = Vec3::Zero();
  Vec3Array x;
  std::vector<double> radius;
};

// Rejects non-finite numbers, non-positive radii, a missing or bad cell line and
// malformed lines, naming the file and line.
TextPacking read_xyzr(const std::string& path);
void write_xyzr(const std::string& path, const TextPacking& p);

}  // namespace hydem
