// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The bending-invariant shape descriptor of thesis 4.6: M reference points spread evenly
// over the surface (farthest point sampling or dart throwing on the eSIG), their M x M
// geodesic distance matrix (GDM) normalised by the sum of its entries, and one B-bin
// histogram per row. Geodesic distances do not change when the shape bends without
// stretching, and the normalisation removes scale, so the histograms describe the shape
// up to isometry and similarity. Only the M x B histograms are stored (thesis 4.6.3).
//
// Binning: the normalised entries are divided by their mean (1 / (M (M - 1)) off the
// diagonal), so a value of 1 is the mean geodesic distance, and bin k of B covers
// [k, k + 1) * HistogramRange / B; larger values go to the last bin. Each row's histogram
// counts the M - 1 distances to the other points, divided by M - 1 (its bins sum to 1), so
// descriptors of different M remain comparable in magnitude.
#include "common/SurfelSet.h"
#include "graph/SurfelGraph.h"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace surfelkit
{
enum class ReferenceSampling
{
  FarthestPoint, // thesis' choice: farthest point sampling
  DartThrowing   // geodesic dart throwing with Poisson radius G_min
};

struct GdmOptions
{
  int ReferenceCount = 256;      // M (thesis: 256; 1000 for high precision)
  int BinCount = 16;             // B (thesis: 16; 64 with M = 1000)
  std::uint64_t Seed = 0;        // the random start of the sampling
  ReferenceSampling Sampling = ReferenceSampling::FarthestPoint;
  double PoissonRadius = 0.0;    // G_min of dart throwing (model units); <= 0: estimated
  double HistogramRange = 3.0;   // the bins span [0, HistogramRange] mean distances
  bool LargestComponentOnly = false; // else a disconnected graph is an error
  // Inputs with more surfels are first thinned on a voxel grid to about this many (one
  // surfel per occupied voxel, the one nearest the voxel's mean; radius at least the
  // voxel size) before the eSIG is built; 0 = never. M = 256 distances binned into B = 16
  // bins do not need 100 K graph vertices, and each of the M distance fields costs time
  // linear in the graph size: a 95 K-surfel humanoid takes 7.5 s on its full graph, 1.6 s
  // of CPU thinned to 30 K; 20 K keeps every bent shape of the benchmark connected.
  std::size_t GraphSurfelLimit = 20000;
  SurfelGraphOptions Graph;      // the eSIG
};

// The stored descriptor: M row histograms of B bins.
struct GdmDescriptor
{
  int ReferenceCount = 0;
  int BinCount = 0;
  double HistogramRange = 0.0;
  std::vector<float> Histograms; // M * B, row-major
  const float* row(int i) const { return Histograms.data() + std::size_t(i) * BinCount; }
};

struct GdmResult
{
  std::vector<std::uint32_t> ReferenceIds; // input ids, in sampling order
  std::vector<float> ReferencePoints;      // their positions, 3 per reference
  std::vector<double> Matrix;              // M * M normalised GDM (entries sum to 1)
  GdmDescriptor Descriptor;
  std::size_t SurfelsUsed = 0;             // graph vertices (after thinning / component cut)
  std::string NormalOrientationWarning;    // normalOrientationWarning of the eSIG (empty: none)
};

// The whole pipeline on one surfel set (points, normals, radii required). Throws
// surfelkit::Error on bad input or options, or on a disconnected eSIG (unless
// LargestComponentOnly). progress, when given, receives fractions in [0, 1] from the
// calling thread. The result depends only on the input and the options (not on the
// number of threads), so descriptors are reproducible byte for byte.
GdmResult computeGeodesicDistanceMatrix(const SurfelView& surfels, const GdmOptions& options = {},
  const std::function<void(double)>& progress = {});

// The row histograms of a normalised M x M matrix (as above).
GdmDescriptor rowHistograms(const std::vector<double>& matrix, int referenceCount, int binCount, double histogramRange);

// Descriptor files: "SurfelKit GDM 1\n", then little-endian uint32 M, uint32 B, float64
// HistogramRange and M * B float32. Written atomically (io/AtomicFile.h).
void writeGdmDescriptor(const std::string& path, const GdmDescriptor& descriptor);
GdmDescriptor readGdmDescriptor(const std::string& path);
// The same from bytes already in memory; name is used in error messages.
GdmDescriptor parseGdmDescriptor(std::string_view bytes, const std::string& name);
// Throws unless M >= 2, B >= 1 and there are M * B finite, non-negative values.
void requireValidDescriptor(const GdmDescriptor& descriptor, const std::string& who);
} // namespace surfelkit
