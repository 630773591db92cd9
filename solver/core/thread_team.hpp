// A fork-join for short parallel regions: the calling thread plus helpers that wait by
// spinning, so that starting a region costs one cache-line hand-off between cores instead
// of a task scheduler's wake-up and steal, which is large against a small scene's work
// per region. The helpers are loops that some thread provider runs (parallel.cpp
// hands them to TBB's workers); a helper that has seen no region for idle_limit leaves,
// and the next region starts a new one.
//
// Nothing waits on a helper that has not started: every piece is claimed by one
// compare-and-swap, the caller claims and runs any piece no helper has taken by the time
// its own is done, and waits only for pieces a helper is already running. So a helper that
// is slow to start, or never starts, costs time, never a hang or a different result (each
// piece writes its own slots; who runs it does not matter).
#pragma once
#include <chrono>
#include <cstdint>
#include <cstddef>
#include <functional>
#include <memory>

namespace hydem::parallel {

class ThreadTeam {
 public:
  // Runs a helper's loop on some other thread, asynchronously.
  using Launch = std::function<void(std::function<void()> helper_loop)>;

  ThreadTeam(int members, Launch launch, std::chrono::microseconds idle_limit = std::chrono::microseconds(2000));
  ~ThreadTeam();  // tells the helpers to leave; does not wait (they share the state)
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int members() const;

  // Runs piece(p) for every p in [0, pieces): piece 0 on the calling thread, piece p on
  // helper p if it takes it in time, else on the caller (pieces beyond members(): on the
  // caller, after the others). Returns when
  // all have run; if pieces threw, rethrows the exception of the lowest such piece.
  // Called from inside a piece, runs every piece on the calling thread.
  template <class Piece>
  void run(std::size_t pieces, Piece& piece) {
    run_pieces(pieces, [](void* ctx, std::size_t p) { (*static_cast<Piece*>(ctx))(p); }, &piece);
  }
  // The same, untyped (no allocation: a function pointer and its context).
  using PieceFn = void (*)(void* ctx, std::size_t p);
  void run_pieces(std::size_t pieces, PieceFn fn, void* ctx);

  // How many pieces other than piece 0 ran on the caller since construction (a test and
  // benchmark counter: 0 when the helpers keep up).
  std::size_t pieces_taken_back() const;

  struct State;  // shared by the team and its helper loops, which may outlive it

 private:
  std::shared_ptr<State> state_;
};

}  // namespace hydem::parallel
