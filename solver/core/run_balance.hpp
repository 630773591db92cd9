// How a parallel loop over items of uneven cost is cut into one contiguous run per
// thread, learnt from the times the runs took. The pair kernel's cost per pair block
// differs with how many of its pairs touch, what they are (hydrate or sand) and how many
// read lines the other core wrote; an even cut of the seeded samples' blocks leaves one
// thread waiting for the other (bench/log.md). A cut never changes a result (every loop
// that uses one gives the same bits for any cut), so it may follow the clock.
#pragma once
#include <cstddef>
#include <vector>

namespace hydem::parallel {

struct RunBalance {
  // Run p's fraction of the items; empty, or of another length, means an even split.
  std::vector<double> share;

  // The cuts for n items in `runs` runs, at multiples of grain (cut[0] = 0, cut[runs] = n,
  // ascending): run p covers [cut[p], cut[p+1]).
  std::vector<std::size_t> cuts(std::size_t n, std::size_t grain, std::size_t runs);

  // Moves the shares toward equal times: run p took seconds[p] over the cut's items. Each
  // step goes `gain` of the way to the shares that would have made this step's times
  // equal at this step's cost per item, a run's share changing by at most `limit` of
  // itself, so that one descheduled thread (this VM stalls a core for milliseconds at
  // times) moves the cut a little, not to the end.
  void learn(const std::vector<std::size_t>& cut, const std::vector<double>& seconds);

  static constexpr double gain = 0.05;
  static constexpr double limit = 0.2;
};

}  // namespace hydem::parallel
