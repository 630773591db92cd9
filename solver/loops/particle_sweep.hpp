// How a per-particle sweep that writes arrays another core read this step runs: at 2+
// threads it asks for those lines early, with intent to write (core/prefetch.hpp has the
// hint). The integration stages write their particles through it.
#pragma once
#include <cstddef>
#include <initializer_list>

#include "core/prefetch.hpp"
#include "core/types.hpp"

namespace hydem::loops {

// Whether a sweep that writes per-particle arrays should ask for their lines early: at 2+
// threads, where another core's pair loop read some of them this step, and where the
// processor has the write prefetch.
bool ask_writes_early();

// How far ahead, in elements, a sweep that writes arrays of Vec3 asks for their lines
// (bench/log.md, "the integration's writes asked for early").
inline constexpr std::size_t write_ahead = 256;

// Runs body(k) for k in [b, e). With `ask_early`, first asks, with intent to write, for
// the lines of each of `arrays` `write_ahead` elements ahead, every 8 elements (8 Vec3 are
// 192 bytes: three lines, one address in each whatever the alignment). For the sweeps that
// write what another core read this step: without the hint their stores to those lines
// wait one at a time for the other core's copy to go (docs/performance.md, "Two threads").
template <class Body>
inline void sweep_writing(std::size_t b, std::size_t e, bool ask_early, Body&& body,
                          std::initializer_list<const Vec3*> arrays) {
  static_assert(sizeof(Vec3) == 24, "eight elements are three cache lines");
  if (!ask_early) {
    for (std::size_t k = b; k < e; ++k) body(k);
    return;
  }
  for (std::size_t k0 = b; k0 < e; k0 += 8) {
    if (k0 + write_ahead + 8 <= e)  // the three lines lie in elements of [b, e)
      for (const Vec3* a : arrays) {
        const char* line = reinterpret_cast<const char*>(a + k0 + write_ahead);
        prefetch_for_write(line);
        prefetch_for_write(line + 64);
        prefetch_for_write(line + 128);
      }
    const std::size_t k1 = k0 + 8 < e ? k0 + 8 : e;
    for (std::size_t k = k0; k < k1; ++k) body(k);
  }
}

// body(k) for the particles [b, e) of a ParticleStage chunk that write `arrays`.
template <class Body>
inline void sweep_particles_writing(std::size_t b, std::size_t e, Body&& body, std::initializer_list<const Vec3*> arrays) {
  sweep_writing(b, e, ask_writes_early(), body, arrays);
}

}  // namespace hydem::loops
