// SPDX-License-Identifier: BSD-3-Clause
// Retrieval scores on a hand-computed 6-object example, the assignment solver against
// brute force, and the .cla and descriptor file formats.
#include "IoTestHelpers.h"

#include "common/Error.h"
#include "retrieval/Assignment.h"
#include "retrieval/Classification.h"
#include "retrieval/GeodesicDistanceMatrix.h"
#include "retrieval/RetrievalScores.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace surfelkit;

namespace
{
// Objects 0, 1, 2 in class A (0) and 3, 4, 5 in class B (1). The rankings (self excluded):
//   q0: 1 A, 3 B, 2 A, 4 B, 5 B    relevant at ranks 1, 3
//   q1: 0 A, 2 A, 3, 4, 5          perfect
//   q2: 1 A, 0 A, 3, 4, 5          perfect
//   q3: 0 A, 4 B, 1 A, 2 A, 5 B    relevant at ranks 2, 5 (nearest neighbour wrong)
//   q4: 3 B, 5 B, 0, 1, 2          perfect
//   q5: 4 B, 0 A, 1 A, 2 A, 3 B    relevant at ranks 1, 5
std::vector<double> sixObjects()
{
  const double upper[6][6] = {
    { 0, 1, 4, 1.2, 6, 7 },
    { 0, 0, 2, 5, 8, 9 },
    { 0, 0, 0, 10, 11, 12 },
    { 0, 0, 0, 0, 1.5, 13 },
    { 0, 0, 0, 0, 0, 2.5 },
    { 0, 0, 0, 0, 0, 0 },
  };
  std::vector<double> d(36);
  for (int i = 0; i < 6; ++i)
  {
    for (int j = 0; j < 6; ++j)
    {
      d[i * 6 + j] = i < j ? upper[i][j] : upper[j][i];
    }
  }
  return d;
}
const std::vector<int> SixClasses = { 0, 0, 0, 1, 1, 1 };
} // namespace

TEST(RetrievalScores, HandComputedSixObjects)
{
  const RetrievalScores s = evaluateRetrieval(sixObjects(), SixClasses);
  ASSERT_EQ(s.Queries.size(), 6u);
  EXPECT_TRUE(s.Skipped.empty());
  // q0: NN 1; first tier: 1 of the 2 relevant in the top 2; second tier: both in the top 4;
  // E (top 5 = all): P = 2/5, R = 1 -> 2 P R / (P + R) = 4/7; DCG: (1 + 1/log2 3) / (1 + 1);
  // interpolated precision 1 up to recall 1/2 (first hit at rank 1), then 2/3.
  const QueryScores& q0 = s.Queries[0];
  EXPECT_EQ(q0.NearestNeighbor, 1.0);
  EXPECT_DOUBLE_EQ(q0.FirstTier, 0.5);
  EXPECT_DOUBLE_EQ(q0.SecondTier, 1.0);
  EXPECT_NEAR(q0.EMeasure, 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(q0.DCG, (1 + 1 / std::log2(3.0)) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(q0.P50, 1.0);
  EXPECT_NEAR(q0.P100, (10 * 1.0 + 10 * 2.0 / 3.0) / 20, 1e-12);
  // q1: perfect.
  const QueryScores& q1 = s.Queries[1];
  EXPECT_EQ(q1.NearestNeighbor, 1.0);
  EXPECT_DOUBLE_EQ(q1.FirstTier, 1.0);
  EXPECT_DOUBLE_EQ(q1.DCG, 1.0);
  EXPECT_DOUBLE_EQ(q1.P100, 1.0);
  // q3: hits at ranks 2 and 5: precision 1/2 and 2/5.
  const QueryScores& q3 = s.Queries[3];
  EXPECT_EQ(q3.NearestNeighbor, 0.0);
  EXPECT_DOUBLE_EQ(q3.FirstTier, 0.5);
  EXPECT_DOUBLE_EQ(q3.SecondTier, 0.5);
  EXPECT_NEAR(q3.EMeasure, 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(q3.DCG, (1 / std::log2(2.0) + 1 / std::log2(5.0)) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(q3.P50, 0.5);
  EXPECT_NEAR(q3.P100, (10 * 0.5 + 10 * 0.4) / 20, 1e-12);
  ASSERT_EQ(q3.Precision.size(), 20u);
  EXPECT_DOUBLE_EQ(q3.Precision[9], 0.5);  // recall 50 %
  EXPECT_DOUBLE_EQ(q3.Precision[10], 0.4); // recall 55 %
  // q5: hits at ranks 1 and 5.
  const QueryScores& q5 = s.Queries[5];
  EXPECT_EQ(q5.NearestNeighbor, 1.0);
  EXPECT_DOUBLE_EQ(q5.FirstTier, 0.5);
  EXPECT_DOUBLE_EQ(q5.SecondTier, 0.5);
  EXPECT_NEAR(q5.DCG, (1 + 1 / std::log2(5.0)) / 2, 1e-12);
  EXPECT_NEAR(q5.P100, (10 * 1.0 + 10 * 0.4) / 20, 1e-12);

  // Micro-averages over the six queries.
  EXPECT_NEAR(s.NearestNeighbor, 5.0 / 6, 1e-12);
  EXPECT_NEAR(s.FirstTier, (0.5 + 1 + 1 + 0.5 + 1 + 0.5) / 6, 1e-12);
  EXPECT_NEAR(s.SecondTier, (1 + 1 + 1 + 0.5 + 1 + 0.5) / 6, 1e-12);
  EXPECT_NEAR(s.EMeasure, 4.0 / 7.0, 1e-12);
  const double dcg3 = (1 + 1 / std::log2(3.0)) / 2, dcg5 = (1 + 1 / std::log2(5.0)) / 2;
  EXPECT_NEAR(s.DCG, (dcg3 + 1 + 1 + dcg5 + 1 + dcg5) / 6, 1e-12);
  EXPECT_NEAR(s.P50, (1 + 1 + 1 + 0.5 + 1 + 1) / 6, 1e-12);
  EXPECT_NEAR(s.P100, ((10 + 20.0 / 3) / 20 + 1 + 1 + 0.45 + 1 + 0.7) / 6, 1e-12);
  ASSERT_EQ(s.RecallLevels.size(), 20u);
  EXPECT_DOUBLE_EQ(s.RecallLevels.front(), 0.05);
  EXPECT_DOUBLE_EQ(s.RecallLevels.back(), 1.0);
  EXPECT_NEAR(s.Precision.front(), 5.5 / 6, 1e-12);
  EXPECT_NEAR(s.Precision.back(), (2.0 / 3 + 1 + 1 + 0.4 + 1 + 0.4) / 6, 1e-12);
}

TEST(RetrievalScores, SmallClassesAreSkippedButStillRanked)
{
  // Objects 0..2 in class A, 3 alone, 4 and 5 a pair: only A's queries count (the others
  // have fewer than 2 other members), but 3..5 still compete in A's rankings.
  const std::vector<int> classes = { 0, 0, 0, 1, 2, 2 };
  const RetrievalScores s = evaluateRetrieval(sixObjects(), classes);
  ASSERT_EQ(s.Queries.size(), 3u);
  EXPECT_EQ(s.Skipped, (std::vector<std::size_t>{ 3, 4, 5 }));
  // q0 as before (3 ranks second but is no longer of a relevant class either way).
  EXPECT_DOUBLE_EQ(s.Queries[0].FirstTier, 0.5);
  EXPECT_NEAR(s.NearestNeighbor, 1.0, 1e-12);
  RetrievalOptions pairs;
  pairs.MinOtherMembers = 1;
  EXPECT_EQ(evaluateRetrieval(sixObjects(), classes, pairs).Queries.size(), 5u);
  iotest::expectError([&] { evaluateRetrieval(sixObjects(), { 0, 1, 2, 3, 4, 5 }); }, { "no class has 3 or more" });
  iotest::expectError([&] { evaluateRetrieval({ 0, 1, 1 }, { 0, 0 }); }, { "N x N" });
  std::vector<double> bad = sixObjects();
  bad[1] = std::nan("");
  iotest::expectError([&] { evaluateRetrieval(bad, SixClasses); }, { "NaN" });
  bad[1] = -0.5;
  iotest::expectError([&] { evaluateRetrieval(bad, SixClasses); }, { "negative entry (-0.5" });
  RetrievalOptions steps;
  steps.RecallSteps = 10001;
  iotest::expectError([&] { evaluateRetrieval(sixObjects(), SixClasses, steps); }, { "at most 10000, got 10001" });
}

TEST(RetrievalScores, SelfIsExcludedEvenWhenOthersAreAtZero)
{
  std::vector<double> d(16, 0.0); // all at distance 0: ties resolved by index
  const RetrievalScores s = evaluateRetrieval(d, { 0, 0, 0, 1 });
  ASSERT_EQ(s.Queries.size(), 3u);
  // q1 ranks 0, 2, 3: both relevant first.
  EXPECT_DOUBLE_EQ(s.Queries[1].FirstTier, 1.0);
  // q2 ranks 0, 1, 3.
  EXPECT_DOUBLE_EQ(s.Queries[2].FirstTier, 1.0);
}

TEST(RetrievalScores, DistanceMatrixImageGroupsClasses)
{
  const std::vector<int> classes = { 1, 0, 1, 0, 1, 0 };
  const GreyImage image = distanceMatrixImage(sixObjects(), classes);
  ASSERT_EQ(image.Width, 6);
  EXPECT_EQ(image.Order, (std::vector<std::size_t>{ 1, 3, 5, 0, 2, 4 }));
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(image.Pixels[k * 6 + k], 0);
  }
  // the largest distance (13, between 3 and 5: rows 1 and 2) is white
  EXPECT_EQ(image.Pixels[1 * 6 + 2], 255);
  EXPECT_EQ(image.Pixels[0 * 6 + 3], std::lround(255.0 * 1 / 13)); // models 1 and 0
  const std::string path = iotest::scratch("distances.pgm");
  writePgm(path, image);
  const std::string bytes = iotest::readBytes(path);
  EXPECT_EQ(bytes.substr(0, 11), "P5\n6 6\n255\n");
  EXPECT_EQ(bytes.size(), 11u + 36u);
}

TEST(Assignment, EqualsBruteForceOnSmallMatrices)
{
  std::mt19937_64 rng(5);
  for (int n = 1; n <= 7; ++n)
  {
    for (int trial = 0; trial < 30; ++trial)
    {
      std::vector<double> cost(n * n);
      for (double& c : cost)
      {
        // integers give many ties, reals none
        c = trial % 2 ? double(rng() % 5) : double(rng() % 100000) / 997.0;
      }
      std::vector<int> perm(n);
      std::iota(perm.begin(), perm.end(), 0);
      double best = std::numeric_limits<double>::infinity();
      do
      {
        double total = 0;
        for (int i = 0; i < n; ++i)
        {
          total += cost[i * n + perm[i]];
        }
        best = std::min(best, total);
      } while (std::next_permutation(perm.begin(), perm.end()));
      const Assignment a = solveAssignment(cost, n);
      EXPECT_NEAR(a.Cost, best, 1e-9) << "n = " << n << ", trial " << trial;
      std::vector<int> columns = a.ColumnOfRow;
      std::sort(columns.begin(), columns.end());
      for (int j = 0; j < n; ++j)
      {
        ASSERT_EQ(columns[j], j) << "not a permutation";
      }
      double total = 0;
      for (int i = 0; i < n; ++i)
      {
        total += cost[i * n + a.ColumnOfRow[i]];
      }
      EXPECT_DOUBLE_EQ(total, a.Cost);
    }
  }
  iotest::expectError([] { solveAssignment({ 1, 2, 3 }, 2); }, { "n x n" });
  iotest::expectError([] { solveAssignment({ 1, std::nan("") , 3, 4 }, 2); }, { "NaN" });
}

TEST(Classification, ClaRoundTripAndErrors)
{
  const std::string text = "PSB 1\n2 5\n\nhumanoid 0 3\nh0\nh1\nh2\n\nsnake 0 2\ns0\ns1\n";
  const Classification c = parseCla(text, "test.cla");
  EXPECT_EQ(c.ClassNames, (std::vector<std::string>{ "humanoid", "snake" }));
  EXPECT_EQ(c.ModelNames, (std::vector<std::string>{ "h0", "h1", "h2", "s0", "s1" }));
  EXPECT_EQ(c.ClassOfModel, (std::vector<int>{ 0, 0, 0, 1, 1 }));
  EXPECT_EQ(c.classOf("s1"), 1);
  EXPECT_EQ(c.classOf("x"), -1);
  const std::string path = iotest::scratch("round.cla");
  writeCla(path, c);
  const Classification back = readCla(path);
  EXPECT_EQ(back.ModelNames, c.ModelNames);
  EXPECT_EQ(back.ClassOfModel, c.ClassOfModel);
  iotest::expectError([] { parseCla("OFF\n", "a.cla"); }, { "a.cla", "PSB 1" });
  iotest::expectError([] { parseCla("PSB 1\n1 3\nc 0 3\na\nb\n", "b.cla"); }, { "b.cla", "ends inside class 'c'" });
  iotest::expectError([] { parseCla("PSB 1\n1 2\nc 0 2\na\na\n", "c.cla"); }, { "line 5", "classified twice" });
  iotest::expectError([] { parseCla("PSB 1\n1 3\nc 0 2\na\nb\n", "d.cla"); }, { "announces 3 models" });
  iotest::expectError([] { parseCla("PSB 1\n1 2\nc 0 x\n", "e.cla"); }, { "line 3", "model count" });
}

TEST(GdmDescriptorFile, RoundTripIsExactAndCorruptionIsNamed)
{
  GdmDescriptor d;
  d.ReferenceCount = 3;
  d.BinCount = 2;
  d.HistogramRange = 3.0;
  d.Histograms = { 0.5f, 0.5f, 1.f, 0.f, 0.25f, 0.75f };
  const std::string path = iotest::scratch("model.gdm");
  writeGdmDescriptor(path, d);
  const GdmDescriptor back = readGdmDescriptor(path);
  EXPECT_EQ(back.ReferenceCount, 3);
  EXPECT_EQ(back.BinCount, 2);
  EXPECT_EQ(back.HistogramRange, 3.0);
  EXPECT_EQ(back.Histograms, d.Histograms);
  const std::string bytes = iotest::readBytes(path);
  EXPECT_EQ(bytes.size(), 16u + 16u + 24u);
  iotest::expectError([&] { readGdmDescriptor(iotest::scratchFile("short.gdm", bytes.substr(0, 40))); },
    { "short.gdm", "truncated" });
  iotest::expectError([&] { readGdmDescriptor(iotest::scratchFile("bad.gdm", "hello")); }, { "bad.gdm", "header" });
  // Counts whose product wraps in 64 bits times 4 (2^31 x 2^31 x 4 = 2^64) once matched a
  // header-only file and threw std::length_error on the resize.
  std::string wrapped = bytes.substr(0, 32);
  for (const int at : { 16, 20 })
  {
    wrapped.replace(at, 4, std::string("\0\0\0\x80", 4)); // 2^31, little-endian
  }
  iotest::expectError([&] { readGdmDescriptor(iotest::scratchFile("wrapped.gdm", wrapped)); },
    { "wrapped.gdm", "truncated or corrupt", "32 bytes; its header's 2147483648 x 2147483648 histogram values need 32 + 4 x" });
  d.Histograms.pop_back();
  iotest::expectError([&] { writeGdmDescriptor(iotest::scratch("never.gdm"), d); }, { "expected M x B = 6" });
}
