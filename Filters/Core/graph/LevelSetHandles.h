// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A handle test for a surfel graph without faces (the Euler characteristic needs them).
//
// On a closed genus-0 surface the front {d = t} of a distance field d cuts the surface
// into pieces each of which meets the front in one loop (every loop on a sphere separates
// it). On a surface with a handle, a front that has wrapped around the handle meets one
// piece in two loops: a torus cut by a band around its tube. The test sweeps thresholds
// t over the distances from one source and, for every connected piece {d > t} of the
// graph, counts the connected parts of its front band t < d <= t + BandEdges mean edge
// lengths that have at least MinFrontSize surfels; two in one piece is a handle.
//
// It sees the graph, not the surface: an eSIG edge that bridges two parts of a genus-0
// surface that nearly touch is a handle of the graph too, and the distances (and a
// spherical map) go through it. Handles thinner than the band go unseen, and whether a
// front splits depends on where its source is. Measured on the 85 closed one-piece
// meshes of libcgal-demo surfelized to 20,000 surfels (25 with handles), before the
// point-set boundary test: from surfel 0 alone (40 thresholds, band 6, fronts of 20)
// it finds 14 and flags camel (its eSIG joins two legs); from surfel 0 and the first two
// or five farthest-point samples 18 or 20, flagging man too (its eSIG is as dense as
// camel's). One
// threshold every half band instead of 40 finds the same 14, so split fronts do not
// fall between thresholds. A band of 3 or 4 edges finds 23-24 but flags 5 genus-0
// meshes (cow, dino and triceratops besides): their fronts break apart. Spherical
// mapping therefore sweeps several references' fields (HandleSources).
#include "graph/SurfelGraph.h"

#include <array>
#include <cstddef>
#include <vector>

namespace surfelkit
{
struct LevelSetHandleOptions
{
  int Thresholds = 40;       // t = k / Thresholds of the largest distance, k = 1 .. Thresholds - 1
  double BandEdges = 6.0;    // front band width in mean edge lengths
  std::size_t MinFrontSize = 20; // surfels; smaller band parts are discretisation
};

struct LevelSetHandle
{
  bool Found = false;
  double Fraction = 0;                       // first t showing one, over the largest distance
  int ThresholdsShowing = 0;                 // how many of the swept t showed one
  std::array<std::array<double, 3>, 2> Fronts{}; // centroids of two fronts of one piece at that t
};

// distances: one value per surfel (input ids), from one source, e.g. distanceField;
// unreachable surfels (infinite) are left out.
LevelSetHandle findLevelSetHandle(
  const SurfelGraph& graph, const std::vector<double>& distances, const LevelSetHandleOptions& options = {});
} // namespace surfelkit
