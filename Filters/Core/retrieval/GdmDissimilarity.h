// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Comparing two GDM descriptors (thesis 4.6.3): every row histogram of one is compared
// with every row histogram of the other, the minimum-weight perfect matching of the two
// sets of M histograms pairs them up (Assignment.h), and the dissimilarity is the sum of
// the matched histogram distances (eq. 4.25). The matching stands in for the unknown
// correspondence of the reference points, so the order in which they were sampled does not
// matter.
#include "retrieval/GeodesicDistanceMatrix.h"

#include <vector>

namespace surfelkit
{
enum class HistogramDistance
{
  // Eq. 4.24: 1/2 sum_k (a_k - b_k)^2 / (a_k + b_k), empty bin pairs skipped (the thesis'
  // fast choice).
  ChiSquare,
  // Eq. 4.23: each histogram becomes a piecewise-linear density through its bin centres,
  // rescaled so that its mean is 1; the L1 distance between f_a(x) and s f_b(s x) is
  // minimised over 100 equally spaced scales s in [2/3, 3/2] and s = 1 (sampled at 2B
  // points of x in [0, 3]). About 100 times slower than ChiSquare.
  ScaleSearch
};

// Eq. 4.24 on two histograms of `bins` bins.
double chiSquareDistance(const float* a, const float* b, int bins);

// M x M row-major: entry (i, j) = distance between row i of a and row j of b. Throws when
// the descriptors differ in M, B or HistogramRange.
std::vector<double> histogramCostMatrix(const GdmDescriptor& a, const GdmDescriptor& b, HistogramDistance distance);

struct GdmMatch
{
  double Dissimilarity = 0.0;    // sum of the matched costs
  std::vector<int> SourceRowOf;  // row i of the first descriptor matched row SourceRowOf[i] of the second
  std::vector<double> Costs;     // the matched cost of each row i
};

GdmMatch matchGdmDescriptors(const GdmDescriptor& a, const GdmDescriptor& b,
  HistogramDistance distance = HistogramDistance::ChiSquare);
} // namespace surfelkit
