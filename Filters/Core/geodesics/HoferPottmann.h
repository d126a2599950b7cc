// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Hofer-Pottmann baseline (Hofer & Pottmann 2004, "Energy-minimizing splines in
// manifolds"): a polyline with its vertices on the MLS surface is a discrete geodesic
// when at every interior vertex the second difference v_{i-1} - 2 v_i + v_{i+1} is
// normal to the surface. The iteration moves each interior vertex towards the midpoint
// of its neighbours within the tangent plane and projects it back onto the surface,
// until the relative change of the length falls below the tolerance.
#include "geodesics/MlsSurface.h"

#include <Eigen/Core>

#include <vector>

namespace surfelkit
{
struct HoferPottmannResult
{
  std::vector<Eigen::Vector3d> Path;
  int Iterations = 0;
  bool Converged = false;
};

// path: the initial polyline (endpoints fixed); its interior vertices are first projected
// onto the surface. tolerance: relative length change between sweeps; maxIterations:
// sweep cap.
HoferPottmannResult hoferPottmann(
  const MlsSurface& surface, std::vector<Eigen::Vector3d> path, double tolerance, int maxIterations);
} // namespace surfelkit
