#include "loops/particle_sweep.hpp"

#include "core/parallel.hpp"

namespace hydem::loops {

bool ask_writes_early() { return parallel::threads() > 1 && can_prefetch_for_write(); }

}  // namespace hydem::loops
