#include "core/thread_team.hpp"

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace hydem::parallel {
namespace {

// One pause of a spinning wait.
void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// After this many pauses without news (tens of us on any x86) a waiting thread, caller
// or helper, yields between looks, so that more threads than cores (a 4-thread test on 2
// cores) still make progress.
constexpr std::uint64_t pauses_before_yield = 4096;

// Spins until done() holds, by that rule.
template <class Done>
void wait_until(Done done) {
  for (std::uint64_t k = 0; !done(); ++k) {
    cpu_relax();
    if (k >= pauses_before_yield) std::this_thread::yield();
  }
}

using clock = std::chrono::steady_clock;

// True once a thread in this team is running a piece: a region started inside a piece
// runs all its pieces inline (no helper would be free to take them).
thread_local bool t_in_piece = false;

}  // namespace

// One line per helper: the caller writes `offered` and reads `finished`; the helper reads
// `offered` and writes `claimed`, `finished` and `error`. Epochs only grow, so an old
// value can never be mistaken for a new offer.
struct alignas(64) Slot {
  std::atomic<std::uint64_t> offered{0};
  std::atomic<std::uint64_t> claimed{0};
  std::atomic<std::uint64_t> finished{0};
  ThreadTeam::PieceFn fn = nullptr;  // fn and ctx: valid for the claimed epoch
  void* ctx = nullptr;
  std::exception_ptr error;
  std::atomic<bool> live{false};  // a helper loop for this slot is running or launched
};

struct ThreadTeam::State {
  int members = 1;
  Launch launch;
  std::chrono::microseconds idle_limit;
  std::atomic<bool> stop{false};
  std::atomic<bool> busy{false};  // a region is running (one caller at a time)
  std::uint64_t epoch = 0;        // the caller's; helpers see it through their slot
  std::vector<Slot> slots;        // [0] unused (piece 0 is the caller's)
  std::atomic<std::size_t> taken_back{0};
};

namespace {

// Claims piece p of `epoch` for the calling thread; false if someone already has.
bool claim(Slot& s, std::uint64_t epoch) {
  std::uint64_t seen = s.claimed.load(std::memory_order_relaxed);
  while (seen < epoch)
    if (s.claimed.compare_exchange_weak(seen, epoch, std::memory_order_acq_rel, std::memory_order_relaxed)) return true;
  return false;
}

// Runs piece p; returns its exception, if any.
std::exception_ptr call_piece(ThreadTeam::PieceFn fn, void* ctx, std::size_t p) {
  std::exception_ptr error;
  t_in_piece = true;
  try {
    fn(ctx, p);
  } catch (...) {
    error = std::current_exception();
  }
  t_in_piece = false;
  return error;
}

void run_piece(Slot& s, std::size_t p, std::uint64_t epoch) {
  s.error = call_piece(s.fn, s.ctx, p);
  s.finished.store(epoch, std::memory_order_release);
}

void helper_loop(const std::shared_ptr<ThreadTeam::State>& st, std::size_t p) {
  Slot& s = st->slots[p];
  std::uint64_t done = 0;
  auto last_work = clock::now();
  for (std::uint64_t k = 0;; ++k) {
    const std::uint64_t offer = s.offered.load(std::memory_order_acquire);
    if (offer > done) {
      if (claim(s, offer)) run_piece(s, p, offer);
      done = offer;
      last_work = clock::now();
      k = 0;
      continue;
    }
    cpu_relax();
    if (k >= pauses_before_yield) std::this_thread::yield();
    if ((k & 255) != 255) continue;
    if (st->stop.load(std::memory_order_relaxed)) break;
    if (clock::now() - last_work < st->idle_limit) continue;
    // Leave, unless an offer came in while leaving (the caller, seeing live, would not
    // have launched another helper).
    s.live.store(false, std::memory_order_seq_cst);
    if (s.offered.load(std::memory_order_seq_cst) == done || s.live.exchange(true)) return;
    last_work = clock::now();
  }
  s.live.store(false);
}

}  // namespace

ThreadTeam::ThreadTeam(int members, Launch launch, std::chrono::microseconds idle_limit)
    : state_(std::make_shared<State>()) {
  state_->members = members < 1 ? 1 : members;
  state_->launch = std::move(launch);
  state_->idle_limit = idle_limit;
  state_->slots = std::vector<Slot>(static_cast<std::size_t>(state_->members));
}

ThreadTeam::~ThreadTeam() { state_->stop.store(true); }

int ThreadTeam::members() const { return state_->members; }

std::size_t ThreadTeam::pieces_taken_back() const { return state_->taken_back.load(); }

void ThreadTeam::run_pieces(std::size_t pieces, PieceFn fn, void* ctx) {
  State& st = *state_;
  if (pieces > static_cast<std::size_t>(st.members)) {  // the extra pieces run here, after the others
    run_pieces(static_cast<std::size_t>(st.members), fn, ctx);
    for (std::size_t p = static_cast<std::size_t>(st.members); p < pieces; ++p) fn(ctx, p);
    return;
  }
  if (pieces <= 1 || t_in_piece || st.busy.exchange(true, std::memory_order_acquire)) {
    for (std::size_t p = 0; p < pieces; ++p) fn(ctx, p);
    return;
  }
  const std::uint64_t epoch = ++st.epoch;
  for (std::size_t p = 1; p < pieces; ++p) {
    Slot& s = st.slots[p];
    s.fn = fn;
    s.ctx = ctx;
    s.error = nullptr;
    s.offered.store(epoch, std::memory_order_seq_cst);
    if (!s.live.load(std::memory_order_seq_cst) && !s.live.exchange(true))
      st.launch([state = state_, p] { helper_loop(state, p); });
  }
  std::exception_ptr first_error = call_piece(fn, ctx, 0);
  for (std::size_t p = 1; p < pieces; ++p) {
    Slot& s = st.slots[p];
    if (claim(s, epoch)) {  // its helper has not come: run it here
      st.taken_back.fetch_add(1, std::memory_order_relaxed);
      run_piece(s, p, epoch);
    } else {
      wait_until([&] { return s.finished.load(std::memory_order_acquire) == epoch; });
    }
    if (s.error && !first_error) first_error = s.error;
  }
  st.busy.store(false, std::memory_order_release);
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace hydem::parallel
