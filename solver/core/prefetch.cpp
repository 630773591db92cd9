#include "core/prefetch.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <cpuid.h>
#endif

namespace hydem {

bool can_prefetch_for_write() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has = [] {
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    if (!__get_cpuid(0x80000001u, &eax, &ebx, &ecx, &edx)) return false;
    return (ecx & (1u << 8)) != 0;  // PRFCHW (AMD: 3DNowPrefetch)
  }();
  return has;
#else
  return true;
#endif
}

}  // namespace hydem
