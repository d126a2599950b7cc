// SPDX-License-Identifier: BSD-3-Clause
#include "retrieval/RetrievalScores.h"

#include "common/Error.h"
#include "io/AtomicFile.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace surfelkit
{
namespace
{
std::size_t checkedSize(const std::vector<double>& distances, const std::vector<int>& classOf)
{
  const std::size_t n = classOf.size();
  if (n < 2 || distances.size() != n * n)
  {
    throw Error("retrieval scores: the distance matrix must be N x N for the N = " + std::to_string(n) +
      " classified models (N >= 2), got " + std::to_string(distances.size()) + " entries.");
  }
  for (double d : distances)
  {
    if (!std::isfinite(d))
    {
      throw Error("retrieval scores: the distance matrix has a NaN or infinite entry.");
    }
    if (d < 0)
    {
      // A negated matrix (similarities for distances) would rank every list backwards.
      throw Error("retrieval scores: the distance matrix has a negative entry (" + shortNumber(d) +
        "); distances are at least 0 (a similarity matrix is not a distance matrix).");
    }
  }
  return n;
}

QueryScores scoreQuery(const std::vector<double>& distances, const std::vector<int>& classOf, std::size_t q,
  int relevant, const RetrievalOptions& options)
{
  const std::size_t n = classOf.size();
  std::vector<std::size_t> ranked;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (k != q)
    {
      ranked.push_back(k);
    }
  }
  const double* row = distances.data() + q * n;
  std::sort(ranked.begin(), ranked.end(),
    [row](std::size_t a, std::size_t b) { return row[a] < row[b] || (row[a] == row[b] && a < b); });

  QueryScores s;
  s.Query = q;
  s.Relevant = relevant;
  const double r = relevant;
  const std::size_t depth = std::min<std::size_t>(options.EMeasureDepth, ranked.size());
  double hits = 0, dcg = 0, ideal = 0, bestPrecision = 0;
  std::vector<double> precisionAtHit; // precision when the h-th relevant model comes up
  for (std::size_t i = 0; i < ranked.size(); ++i)
  {
    const bool isRelevant = classOf[ranked[i]] == classOf[q];
    const double discount = i == 0 ? 1.0 : 1.0 / std::log2(double(i + 1));
    if (isRelevant)
    {
      hits += 1;
      dcg += discount;
      precisionAtHit.push_back(hits / double(i + 1));
    }
    if (i < std::size_t(relevant))
    {
      ideal += discount;
    }
    if (i == 0)
    {
      s.NearestNeighbor = isRelevant ? 1 : 0;
    }
    if (i + 1 == std::size_t(relevant))
    {
      s.FirstTier = hits / r;
    }
    if (i + 1 == std::min<std::size_t>(2 * relevant, ranked.size()))
    {
      s.SecondTier = hits / r;
    }
    if (i + 1 == depth)
    {
      const double p = hits / double(depth), rec = hits / r;
      s.EMeasure = hits > 0 ? 2 * p * rec / (p + rec) : 0.0;
    }
  }
  s.DCG = dcg / ideal;
  // Interpolated precision at recall level l / G: the best precision at the hits h with
  // h / R >= l / G, i.e. h >= ceil(l R / G).
  const int g = options.RecallSteps;
  s.Precision.resize(g);
  std::vector<double> bestFrom(precisionAtHit.size() + 1, 0.0);
  for (std::size_t h = precisionAtHit.size(); h-- > 0;)
  {
    bestPrecision = std::max(bestPrecision, precisionAtHit[h]);
    bestFrom[h] = bestPrecision;
  }
  double sum50 = 0, sum100 = 0;
  int levels50 = 0;
  for (int l = 1; l <= g; ++l)
  {
    // the first hit count reaching recall l / G (a small tolerance for l R / G integral)
    const std::size_t need = static_cast<std::size_t>(std::ceil(double(l) * r / g - 1e-9));
    const double p = bestFrom[std::max<std::size_t>(need, 1) - 1];
    s.Precision[l - 1] = p;
    sum100 += p;
    if (2 * l <= g)
    {
      sum50 += p;
      ++levels50;
    }
  }
  s.P50 = levels50 > 0 ? sum50 / levels50 : 0.0;
  s.P100 = sum100 / g;
  return s;
}
} // namespace

RetrievalScores evaluateRetrieval(
  const std::vector<double>& distances, const std::vector<int>& classOf, const RetrievalOptions& options)
{
  const std::size_t n = checkedSize(distances, classOf);
  if (options.RecallSteps < 1 || options.EMeasureDepth < 1 || options.MinOtherMembers < 1)
  {
    throw Error("retrieval scores: RecallSteps, EMeasureDepth and MinOtherMembers must be at least 1.");
  }
  if (options.RecallSteps > 10000)
  {
    // Each step scans every query's ranking: 1e8 steps on 9 models took 78 s.
    throw Error("retrieval scores: RecallSteps must be at most 10000, got " + std::to_string(options.RecallSteps) + ".");
  }
  std::map<int, int> classSize;
  for (int c : classOf)
  {
    ++classSize[c];
  }
  RetrievalScores scores;
  for (int l = 1; l <= options.RecallSteps; ++l)
  {
    scores.RecallLevels.push_back(double(l) / options.RecallSteps);
  }
  scores.Precision.assign(options.RecallSteps, 0.0);
  for (std::size_t q = 0; q < n; ++q)
  {
    const int relevant = classSize[classOf[q]] - 1;
    if (classOf[q] < 0 || relevant < options.MinOtherMembers)
    {
      scores.Skipped.push_back(q);
      continue;
    }
    scores.Queries.push_back(scoreQuery(distances, classOf, q, relevant, options));
  }
  if (scores.Queries.empty())
  {
    throw Error("retrieval scores: no class has " + std::to_string(options.MinOtherMembers + 1) +
      " or more models, so there is no query to evaluate.");
  }
  for (const QueryScores& s : scores.Queries)
  {
    scores.NearestNeighbor += s.NearestNeighbor;
    scores.FirstTier += s.FirstTier;
    scores.SecondTier += s.SecondTier;
    scores.EMeasure += s.EMeasure;
    scores.DCG += s.DCG;
    scores.P50 += s.P50;
    scores.P100 += s.P100;
    for (int l = 0; l < options.RecallSteps; ++l)
    {
      scores.Precision[l] += s.Precision[l];
    }
  }
  const double count = double(scores.Queries.size());
  for (double* v : { &scores.NearestNeighbor, &scores.FirstTier, &scores.SecondTier, &scores.EMeasure, &scores.DCG,
         &scores.P50, &scores.P100 })
  {
    *v /= count;
  }
  for (double& p : scores.Precision)
  {
    p /= count;
  }
  return scores;
}

GreyImage distanceMatrixImage(const std::vector<double>& distances, const std::vector<int>& classOf)
{
  const std::size_t n = checkedSize(distances, classOf);
  GreyImage image;
  image.Width = image.Height = static_cast<int>(n);
  image.Order.resize(n);
  std::iota(image.Order.begin(), image.Order.end(), std::size_t(0));
  std::stable_sort(image.Order.begin(), image.Order.end(),
    [&](std::size_t a, std::size_t b) { return classOf[a] < classOf[b]; });
  const double largest = *std::max_element(distances.begin(), distances.end());
  image.Pixels.resize(n * n);
  for (std::size_t r = 0; r < n; ++r)
  {
    for (std::size_t c = 0; c < n; ++c)
    {
      const double d = distances[image.Order[r] * n + image.Order[c]];
      image.Pixels[r * n + c] =
        static_cast<std::uint8_t>(largest > 0 ? std::lround(255.0 * std::max(0.0, d) / largest) : 0);
    }
  }
  return image;
}

void writePgm(const std::string& path, const GreyImage& image)
{
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "P5\n" << image.Width << " " << image.Height << "\n255\n";
    out.write(reinterpret_cast<const char*>(image.Pixels.data()), static_cast<std::streamsize>(image.Pixels.size()));
  });
}
} // namespace surfelkit
