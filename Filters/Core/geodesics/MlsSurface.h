// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A moving-least-squares surface over a surfel set (point-set surface in the sense of
// Alexa et al. / Levin), used two ways: as the surface model of the energy-minimising
// geodesics (distance = distance to the projection) and by the Hofer-Pottmann baseline.
//
// Projection of q: fit a local surface to the surfels near q (positions and normals,
// Gaussian weights exp(-|p_i - q|^2 / h^2)), move q to its closest point on it, and
// repeat until the step is below Tolerance * h. Two fits:
//  - Sphere (default): an algebraic sphere (APSS, Guennebaud and Gross 2007), which
//    follows curved surfaces;
//  - Plane: the plane through the weighted centroid with the weighted mean normal (the
//    weighted-average projection of Alexa et al. / Adamson and Alexa), the operator of
//    the thesis' era; it shrinks curved surfaces by about h^2 k / 2 and lets noise through
//    more, which is what the thesis' Hofer-Pottmann figures reflect.
// The bandwidth h is BandwidthFactor times the mean surfel radius (the "stated bandwidth
// rule"); surfels beyond 3 h are ignored.
#include "common/KdTree.h"
#include "common/SurfelSet.h"

#include <Eigen/Core>

#include <vector>

namespace surfelkit
{
enum class MlsFit
{
  Sphere,
  Plane
};

struct MlsOptions
{
  MlsFit Fit = MlsFit::Sphere;
  double BandwidthFactor = 2.0; // h = factor * mean surfel radius
  int MaxIterations = 20;
  double Tolerance = 1e-7; // relative to h
};

class MlsSurface
{
public:
  // Needs points, normals and radii; throws surfelkit::Error otherwise. The surfel
  // arrays must outlive the surface.
  MlsSurface(const SurfelView& surfels, const MlsOptions& options = {});

  // Projects q onto the surface; normal (optional) receives the unit surface normal
  // there. Returns false when no surfel lies within 3 h of q (q is left unchanged).
  bool project(const Eigen::Vector3d& q, Eigen::Vector3d& projected, Eigen::Vector3d* normal = nullptr) const;

  // The centre and unit normal of the surfel nearest to q.
  void nearestSurfel(const Eigen::Vector3d& q, Eigen::Vector3d& centre, Eigen::Vector3d& normal) const;

  double bandwidth() const { return Bandwidth; }

private:
  SurfelView Surfels;
  MlsOptions Options;
  KdTree Tree;
  double Bandwidth = 0;
};
} // namespace surfelkit
