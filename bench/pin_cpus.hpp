// Pinning for the machine probes (core_handoff, shared_line_writes): both measure the
// first two CPUs this process may run on, with one thread pinned to each.
#pragma once
#include <pthread.h>
#include <sched.h>

#include <vector>

namespace probe {

inline bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

// The first two allowed CPUs, or fewer when fewer are allowed.
inline std::vector<int> first_two_cpus() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE && cpus.size() < 2; ++c)
    if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
  return cpus;
}

}  // namespace probe
