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
// spherical map) go through it. Handles shorter than a threshold step or thinner than
// the band go unseen. Measured on libcgal-demo's closed meshes surfelized to 20,000
// surfels, from surfel 0 (40 thresholds, band 6, fronts of 20): of 52 genus-0 meshes it
// flags camel (its eSIG joins two legs) and part; of 24 with handles it finds 14
// (3torus, knot, knot1, eight, pipe, torus_quad, double-torus-example, joint, rotor,
// rotor_small, turbine, mpi_triang, elephant, bones), not the other 10 (cheese,
// couplingdown, femur, anchor, anchor_dense, helmet, pinion, pinion_small, P, hole:
// mostly small holes through plates, whose split fronts fall between two thresholds).
// With a band of 3 edges, dino's fronts broke apart into false handles.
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
