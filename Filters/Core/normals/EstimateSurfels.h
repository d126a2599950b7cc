// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Plain point cloud -> surfels (thesis 2.1): a normal and a radius per point.
//
// Normals: the direction of least variance (PCA) of the NeighborCount nearest points,
// the point itself included (as in vtkPCANormalEstimation). With Fit Quadric (default)
// that plane is only the frame: a height field h = a x^2 + b xy + c y^2 + d x + e y + f
// over it is fitted by least squares to the max(NeighborCount, 18) nearest points, and
// the normal is the fitted surface's at the point, (-d, -e, 1) in the frame (the 2-jet
// of Cazals and Pouget, as CGAL's jet_estimate_normals fits). Why: the plane's normal
// is the one at the neighbourhood's centroid, which on curved surfaces lies off the point
// where the sampling is uneven. Measured on libcgal-demo's sphere926.pwn (a latitude-
// longitude grid of a sphere: 21 rings of 44 points and the poles, the rings near the
// poles far tighter along than across): mean normal error 1.96 degrees for the plane,
// 0.045 for the quadric, and Energy geodesics on the surfels 0.151 % against 0.009 % EG.
// Where the neighbours do not determine the quadric (collinear points) or its normal
// lies over 30 degrees from the plane's (a one-sided rim under noise, where the slope at
// the point is an extrapolation) the plane's normal is kept. Their signs are made
// consistent as in Hoppe et al. 1992: over the symmetric kNN graph, orientation spreads
// from a seed along the edges of a maximum-|n_i . n_j| spanning tree (Prim's order), so
// it crosses the most parallel neighbour pairs first and avoids flipping across thin
// or sharp parts where possible. Each connected component is seeded at its highest
// point (largest z) with n_z >= 0.
//
// OrientOutward then decides the sign of each whole component by the divergence
// theorem: for a closed, outward oriented surface the integral of (p - c) . n over the
// area is 3 * volume > 0 for any centre c. We evaluate sum_i r_i^2 (p_i - c) . n_i with c
// the component's centroid and flip the component when it is clearly negative (below
// -1 % of sum_i r_i^2 |p_i - c|). This holds for non-convex closed shapes too, as long as
// the sampling density is roughly even (r_i^2 stands in for the area per sample).
// Limits: for open surfaces the sign is a guess that points the normals to the convex
// side; for nearly flat pieces (|sum| below the 1 % band) the Hoppe seed (+z at the
// highest point) is kept; a thin closed sheet sampled too coarsely to separate its two
// sides merges them into one inconsistent component, which no sign fixes.
//
// Radii: r_i = distance to the RadiusNeighbor-th nearest other point (default 9, the
// farthest point of the default PCA neighbourhood). Coverage needs every surface point q
// to lie on some disk, which holds when the disk of q's nearest sample p reaches all of
// p's Voronoi cell. On even samplings the farthest Delaunay neighbour (the 6th to 8th
// nearest point) suffices, but irregular samplings have holes whose boundary samples see
// most of their neighbours on one side. Measured on uniform random samplings of a square
// (10 x 5,000 points, 200,000 interior queries), k_r = 6, 7, 8 leave 48, 8, 1 queries
// uncovered and k_r = 9 none; since random samples grow r only as sqrt(k_r), 9 costs
// about 6 % more radius than 8. (Regular grids are the exception: there the 9th nearest
// point is 2 spacings away while 8 already reaches the diagonal; pass 8 for them.)
#include "common/SurfelSet.h"

#include <cstddef>
#include <functional>
#include <string>

namespace surfelkit
{
enum class NormalFit
{
  Plane,  // the PCA plane's normal
  Quadric // the normal at the point of a quadric height field fitted over that plane (see above)
};

struct EstimateSurfelsOptions
{
  int NeighborCount = 10;    // k >= 3: PCA neighbourhood, the point itself included; 0: chosen (below)
  NormalFit Fit = NormalFit::Quadric;
  int RadiusNeighbor = 9;    // k_r >= 1: the radius reaches the k_r-th nearest other point
  bool OrientOutward = true; // per component, outward for closed surfaces (see above)
};

// What estimateSurfels measured of its own normals.
struct EstimateSurfelsReport
{
  // Median over the points of sqrt(lambda_0 / lambda_1) (lambda_0 <= lambda_1 the two
  // smallest eigenvalues of the NeighborCount-point PCA neighbourhood's covariance; 1
  // where lambda_1 = 0, collinear neighbours): how thick the neighbourhood
  // is across the fitted plane against its narrower width. Measured at NeighborCount 10:
  // clean scans 0.0-0.1 (libcgal-demo's kitten.xyz 0.07), coarse meshes' vertices and
  // sharp CAD samplings 0.2-0.45 (elephant 0.32, bull 0.30, building.ply 0.26,
  // fin90_with_PCA_normals.xyz 0.45); points scattered by about their spacing 0.67
  // (sphere_20k.xyz, blobby.xyz, and oneK.xyz's random points in a cube), where the
  // fitted planes are nearly arbitrary: sphere_20k's normals lie 42 degrees off at the
  // median. More neighbours first raise it, then bring it down slowly (sphere_20k: 0.70
  // at 40, 0.59 at 80, 0.52 at 120, with median normal errors of 13, 6 and 4 degrees), so
  // the warning clears near 80. Meshes of at most 90 vertices read
  // 0.69-0.92 too (the icosahedron 0.81): 10 neighbours span the whole shape.
  double MedianThickness = 0;
  // The k used: NeighborCount, or with NeighborCount 0 the smallest of 10, 20, 40, 80,
  // 160 (at most N / 8; 10 always) whose MedianThickness, probed on up to 2,000 points,
  // is at most 0.6, else the thinnest (sphere_20k.xyz: 80; clean scans and coarse
  // meshes: 10).
  int NeighborCountUsed = 0;
  // Non-empty when MedianThickness is over 0.6: the message for the user.
  std::string Warning;
};

// Returns a set with the input's points (copied), unit normals and radii.
// progress, when given, is called from the calling thread with fractions in [0, 1];
// diagnostics, when given, receives the measure above.
// Throws surfelkit::Error for an empty input, NaN/Inf coordinates, fewer points than
// NeighborCount, bad options, or two points at the same position (naming both ids).
SurfelSet estimateSurfels(const SurfelView& cloud, const EstimateSurfelsOptions& options = {},
  const std::function<void(double)>& progress = {}, EstimateSurfelsReport* diagnostics = nullptr);
} // namespace surfelkit
