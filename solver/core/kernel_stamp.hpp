// Which step, and which pair store, a per-step product of the contact kernel was formed
// for: its block sums for the stress servo, its deepest overlaps for the guards, its list
// of touching slots for the force gather. A reader takes the product only when the stamp
// is for this step and for a store of as many slots (a step the kernel skipped it, or a
// rebuild since, and the reader forms its own answer or stops).
#pragma once
#include <cstddef>
#include <cstdint>

namespace hydem {

struct KernelStamp {
  static constexpr std::uint64_t none = ~std::uint64_t(0);
  std::uint64_t step = none;
  std::size_t pairs = 0;

  void set(std::uint64_t s, std::size_t n) {
    step = s;
    pairs = n;
  }
  void clear() { step = none; }
  bool is_for(std::uint64_t s, std::size_t n) const { return step != none && step == s && pairs == n; }
};

}  // namespace hydem
