/// @file test_thread_share.cpp
/// ThreadShare (apps/run/ThreadShare.hpp): a run takes the cores that other processes leave
/// free, changes only after several readings in a row agree, and readRunnable() sees the
/// threads of its own process that are busy.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "apps/run/ThreadShare.hpp"

namespace {

using slamsph::app::RunnableCount;
using slamsph::app::ThreadShare;
using slamsph::app::ThreadShareParams;

/// A reading: `others` runnable tasks besides this process's `own`.
RunnableCount reading(int others, int own) {
  return {others + own, own, true};
}

TEST(ThreadShare, TakesTheCoresOthersLeaveFree) {
  const ThreadShare share(ThreadShareParams{4, 4});
  EXPECT_EQ(share.target(reading(0, 4)), 4);
  EXPECT_EQ(share.target(reading(1, 4)), 3);
  EXPECT_EQ(share.target(reading(3, 1)), 1);
  EXPECT_EQ(share.target(reading(9, 2)), 1);  // never fewer than one
  // A process with fewer threads than cores never asks for more than it has.
  EXPECT_EQ(ThreadShare(ThreadShareParams{2, 8}).target(reading(0, 2)), 2);
  EXPECT_EQ(share.target(RunnableCount{}), 4);  // no reading: all threads
}

TEST(ThreadShare, ChangesOnlyAfterReadingsInARowAgree) {
  ThreadShareParams p{2, 2};
  p.samples_to_drop = 2;
  p.samples_to_rise = 5;
  ThreadShare share(p);
  // One busy reading (a short command) changes nothing.
  EXPECT_EQ(share.observe(reading(2, 2)), 2);
  EXPECT_EQ(share.observe(reading(0, 2)), 2);
  EXPECT_EQ(share.observe(reading(2, 2)), 2);
  // Another run holds both cores: down to one thread at the second reading in a row.
  EXPECT_EQ(share.observe(reading(2, 2)), 1);
  EXPECT_EQ(share.changes(), 1);
  // The other run at one thread too: one each, stable.
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(share.observe(reading(1, 1)), 1);
  // It ends: both threads again after five free readings, not before.
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(share.observe(reading(0, 1)), 1);
  EXPECT_EQ(share.observe(reading(0, 1)), 2);
  EXPECT_EQ(share.changes(), 2);
  EXPECT_EQ(share.fewest(), 1);
}

TEST(ThreadShare, ReadsAtTheSamplingInterval) {
  ThreadShareParams p{2, 2};
  p.sample_every_s = 0.1;
  p.samples_to_drop = 1;
  ThreadShare share(p);
  int probes = 0;
  auto busy = [&] {
    ++probes;
    return reading(2, 2);
  };
  EXPECT_EQ(share.poll(0.0, busy), 1);
  EXPECT_EQ(probes, 1);
  share.poll(0.05, busy);  // not due: no reading
  EXPECT_EQ(probes, 1);
  share.poll(0.1, busy);
  EXPECT_EQ(probes, 2);
}

TEST(ThreadShare, ReadsTheBusyThreadsOfThisProcess) {
  std::atomic<bool> stop{false};
  std::thread spinner([&] {
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  const RunnableCount r = slamsph::app::readRunnable();
  stop = true;
  spinner.join();
  ASSERT_TRUE(r.valid) << "/proc/loadavg or /proc/self/task unreadable";
  EXPECT_GE(r.own, 2);  // this thread and the spinner are both runnable
  EXPECT_GE(r.total, r.own);
}

}  // namespace
