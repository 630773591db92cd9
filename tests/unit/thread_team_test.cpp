// The spinning fork-join (core/thread_team): every piece runs exactly once, piece 0 on
// the caller; a helper that never starts costs time, never a hang (the caller takes its
// piece back); the lowest piece's exception reaches the caller and the team stays usable;
// a region inside a piece runs inline; idle helpers leave and are started again.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/thread_team.hpp"

namespace hydem::parallel {
namespace {

// Starts each helper loop on its own std::thread; joined when the launcher goes.
struct ThreadLauncher {
  std::mutex m;
  std::vector<std::thread> threads;
  std::atomic<int> launches{0};
  std::atomic<int> exits{0};  // helper loops that have returned
  ThreadTeam::Launch launch() {
    return [this](std::function<void()> loop) {
      ++launches;
      std::lock_guard<std::mutex> lock(m);
      threads.emplace_back([this, loop = std::move(loop)] {
        loop();
        ++exits;
      });
    };
  }
  ~ThreadLauncher() {
    for (auto& t : threads) t.join();
  }
};

TEST(ThreadTeam, EveryPieceRunsOnceAndPieceZeroOnTheCaller) {
  for (int members : {2, 3, 4}) {
    ThreadLauncher threads;
    {
      ThreadTeam team(members, threads.launch());
      const std::thread::id caller = std::this_thread::get_id();
      std::vector<long> runs(static_cast<std::size_t>(members), 0);  // one writer per slot
      bool zero_on_caller = true;
      for (int r = 0; r < 20000; ++r) {
        auto piece = [&](std::size_t p) {
          ++runs[p];
          if (p == 0 && std::this_thread::get_id() != caller) zero_on_caller = false;
        };
        team.run(static_cast<std::size_t>(members), piece);
      }
      for (int p = 0; p < members; ++p) EXPECT_EQ(runs[static_cast<std::size_t>(p)], 20000) << "members " << members;
      EXPECT_TRUE(zero_on_caller);
      // Fewer pieces than members: only those run.
      std::vector<long> few(static_cast<std::size_t>(members), 0);
      auto piece = [&](std::size_t p) { ++few[p]; };
      team.run(1, piece);
      team.run(2, piece);
      EXPECT_EQ(few[0], 2);
      EXPECT_EQ(few[1], 1);
      for (int p = 2; p < members; ++p) EXPECT_EQ(few[static_cast<std::size_t>(p)], 0);
    }
    EXPECT_GE(threads.launches.load(), members - 1);
  }
}

TEST(ThreadTeam, AHelperThatNeverStartsIsNotWaitedFor) {
  std::vector<std::function<void()>> never_run;  // launched loops are kept, not run
  ThreadTeam team(3, [&](std::function<void()> loop) { never_run.push_back(std::move(loop)); });
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<int> runs(3, 0);
  bool all_on_caller = true;
  for (int r = 0; r < 100; ++r) {
    auto piece = [&](std::size_t p) {
      ++runs[p];
      all_on_caller = all_on_caller && std::this_thread::get_id() == caller;
    };
    team.run(3, piece);
  }
  EXPECT_EQ(runs, std::vector<int>(3, 100));
  EXPECT_TRUE(all_on_caller);
  EXPECT_EQ(team.pieces_taken_back(), 200u);
  EXPECT_EQ(never_run.size(), 2u);  // one launch per helper: it is still "starting"
}

TEST(ThreadTeam, TheLowestPiecesExceptionReachesTheCaller) {
  ThreadLauncher threads;
  ThreadTeam team(4, threads.launch());
  for (int r = 0; r < 50; ++r) {
    std::vector<int> runs(4, 0);
    auto piece = [&](std::size_t p) {
      ++runs[p];
      if (p == 3) throw std::runtime_error("piece 3");
      if (p == 2) throw std::runtime_error("piece 2");
    };
    try {
      team.run(4, piece);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "piece 2");
    }
    EXPECT_EQ(runs, std::vector<int>(4, 1));  // the others still ran
  }
  std::vector<int> runs(4, 0);
  auto piece = [&](std::size_t p) { ++runs[p]; };
  team.run(4, piece);
  EXPECT_EQ(runs, std::vector<int>(4, 1));
}

TEST(ThreadTeam, ARegionInsideAPieceRunsInline) {
  ThreadLauncher threads;
  ThreadTeam team(2, threads.launch());
  std::vector<int> inner_ok(2, 0);
  for (int r = 0; r < 200; ++r) {
    auto outer = [&](std::size_t p) {
      const std::thread::id me = std::this_thread::get_id();
      bool here = true;
      auto inner = [&](std::size_t) { here = here && std::this_thread::get_id() == me; };
      team.run(2, inner);
      inner_ok[p] += here;
    };
    team.run(2, outer);
  }
  EXPECT_EQ(inner_ok, std::vector<int>(2, 200));
}

TEST(ThreadTeam, IdleHelpersLeaveAndAreStartedAgain) {
  ThreadLauncher threads;
  {
    ThreadTeam team(2, threads.launch(), std::chrono::microseconds(200));
    std::vector<int> runs(2, 0);
    auto piece = [&](std::size_t p) { ++runs[p]; };
    team.run(2, piece);
    // The helper leaves after 200 us idle; on a loaded machine it may start late and be
    // descheduled, so wait for it to have left (not a fixed time), up to a minute.
    for (int k = 0; k < 6000 && threads.exits.load() < 1; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_EQ(threads.exits.load(), 1) << "the idle helper did not leave within a minute";
    team.run(2, piece);
    EXPECT_EQ(runs, std::vector<int>(2, 2));
    EXPECT_EQ(threads.launches.load(), 2);
  }
}

TEST(ThreadTeam, MorePiecesThanMembersAllRun) {
  std::vector<std::function<void()>> never_run;
  ThreadTeam team(2, [&](std::function<void()> loop) { never_run.push_back(std::move(loop)); });
  std::vector<int> runs(5, 0);
  auto piece = [&](std::size_t p) { ++runs[p]; };
  team.run(5, piece);
  EXPECT_EQ(runs, std::vector<int>(5, 1));
}

}  // namespace
}  // namespace hydem::parallel
