// Cache hints. No result depends on them: a hint moves a line earlier, never a value.
#pragma once
#include <cstddef>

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

}  // namespace hydem
