// Cache hints. No result depends on them: a hint moves a line earlier, never a value.
#pragma once
#include <cstddef>
#include <initializer_list>

#include "core/types.hpp"

namespace hydem {

// Asks for the line holding `p`, to be read.
inline void prefetch_for_read([[maybe_unused]] const void* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p, 0, 3);
#endif
}

// Asks for the line holding `p` with intent to write: the other cores' copies are dropped
// now, so that a later store does not wait for them. GCC turns __builtin_prefetch(p, 1)
// into a read prefetch unless the target has PRFCHW, which the x86-64 baseline lacks, so
// there the instruction is written out; call it only where can_prefetch_for_write() says.
inline void prefetch_for_write([[maybe_unused]] const void* p) {
#if defined(__x86_64__) && defined(__GNUC__)
  asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(p)));
#elif defined(__GNUC__)
  __builtin_prefetch(p, 1, 3);
#endif
}

// Whether this processor has the write prefetch (CPUID's PRFCHW bit on x86-64).
bool can_prefetch_for_write();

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

}  // namespace hydem
