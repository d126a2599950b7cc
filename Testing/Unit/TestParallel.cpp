// SPDX-License-Identifier: BSD-3-Clause
#include "common/Parallel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace surfelkit;

namespace
{
// Runs one loop over n items on the team and checks that each item was visited once.
void expectEachItemOnce(LoopTeam& team, std::size_t n, std::size_t minPerChunk)
{
  std::vector<int> visits(n, 0);
  team.run(n, [&](std::size_t begin, std::size_t end) {
    ASSERT_LE(begin, end);
    ASSERT_LE(end, n);
    for (std::size_t i = begin; i < end; ++i)
    {
      ++visits[i];
    }
  }, minPerChunk);
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_EQ(visits[i], 1) << "item " << i << " of " << n << " on " << team.threads() << " threads";
  }
}
} // namespace

TEST(LoopTeam, VisitsEveryItemOnceOnAnyNumberOfThreads)
{
  for (unsigned threads : { 1u, 2u, 3u, 5u })
  {
    LoopTeam team(threads);
    EXPECT_EQ(team.threads(), threads);
    for (std::size_t n : { 0, 1, 31, 32, 64, 100, 257, 1000, 4099 })
    {
      expectEachItemOnce(team, n, 32);
      expectEachItemOnce(team, n, 1);
    }
  }
}

TEST(LoopTeam, ManyShortLoopsInARowLoseNoItem)
{
  // Loops far shorter than a helper's wake-up, one after another: a helper still on one
  // loop must never take a chunk of the next.
  LoopTeam team(3);
  std::vector<int> visits(200, 0);
  const std::function<void(std::size_t, std::size_t)> body = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      ++visits[i];
    }
  };
  const int loops = 20000;
  for (int k = 0; k < loops; ++k)
  {
    team.run(visits.size() - std::size_t(k % 7), body, 4);
  }
  for (std::size_t i = 0; i < visits.size(); ++i)
  {
    int expected = 0;
    for (int k = 0; k < loops; ++k)
    {
      expected += i < visits.size() - std::size_t(k % 7) ? 1 : 0;
    }
    ASSERT_EQ(visits[i], expected) << "item " << i;
  }
}

TEST(LoopTeam, WorksAfterItsHelpersFellAsleep)
{
  LoopTeam team(2);
  expectEachItemOnce(team, 500, 8);
  std::this_thread::sleep_for(std::chrono::milliseconds(20)); // past the helpers' spinning
  expectEachItemOnce(team, 500, 8);
}

TEST(LoopTeam, RethrowsTheFirstErrorAndStaysUsable)
{
  LoopTeam team(2);
  EXPECT_THROW(team.run(1000, [](std::size_t begin, std::size_t end) {
    if (begin <= 700 && 700 < end)
    {
      throw std::runtime_error("chunk failed");
    }
  }, 8), std::runtime_error);
  expectEachItemOnce(team, 1000, 8);
}

TEST(LoopTeam, RethrowsTheErrorOfTheLowestChunkThatFailed)
{
  // The low chunk fails late and the high one early: the error is still the one a loop
  // on one thread would meet first.
  LoopTeam team(2);
  for (int k = 0; k < 20; ++k)
  {
    try
    {
      team.run(1000, [](std::size_t begin, std::size_t end) {
        if (begin <= 100 && 100 < end)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
          throw std::runtime_error("low");
        }
        if (begin <= 900 && 900 < end)
        {
          throw std::logic_error("high");
        }
      }, 8);
      FAIL() << "no error";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_STREQ(e.what(), "low");
    }
    catch (const std::logic_error&)
    {
      FAIL() << "the error of the higher chunk came through, round " << k;
    }
  }
}
