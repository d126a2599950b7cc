// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEstimateSurfels
 * @brief   turns a plain point cloud into surfels: a normal and a radius per point
 *
 * Normals come from a PCA of each point's NeighborCount nearest points (the point
 * included), refined by default (NormalFit QUADRIC) to the normal at the point of a
 * quadric height field fitted over that plane to at least 18 neighbours, and are
 * oriented consistently by propagation along a maximum-|n_i . n_j|
 * spanning tree of the kNN graph (Hoppe et al.), seeded per connected component at its
 * highest point. With OrientOutward each component is then flipped so that the area
 * weighted sum of (p - centroid) . n is positive, which is outward for any closed,
 * evenly sampled surface (divergence theorem); nearly flat pieces keep the seed's +z.
 * Radius is the distance to the RadiusNeighbor-th nearest other point, chosen so that
 * the disks cover the sampled surface without holes even for irregular samplings.
 *
 * The output has the input's points (as floats), point arrays and field arrays plus
 * `Normals` (active normals) and `Radius`, one vertex cell per point, and the field
 * arrays `NeighborCountUsed` and `MedianThickness` (see below). Fails with one message
 * for an empty input, NaN/Inf coordinates, fewer points than NeighborCount or duplicate
 * points (naming their ids). Warns when the neighbourhoods are at the median more than
 * 0.6 times as thick across their fitted planes as they are wide: the points then
 * scatter by about their spacing (or are too few for the shape), the normals are nearly
 * arbitrary, and a larger NeighborCount is needed (libcgal-demo's sphere_20k.xyz: 10
 * neighbours give normals 42 degrees off at the median, 120 give 4).
 *
 * @sa vtkPCANormalEstimation vtkSurfelGraph
 */
#ifndef vtkEstimateSurfels_h
#define vtkEstimateSurfels_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class SURFELKITFILTERS_EXPORT vtkEstimateSurfels : public vtkPolyDataAlgorithm
{
public:
  static vtkEstimateSurfels* New();
  vtkTypeMacro(vtkEstimateSurfels, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of NormalFit.
  enum NormalFits
  {
    PLANE = 0,  ///< the PCA plane's normal (the normal at the neighbourhood's centroid)
    QUADRIC = 1 ///< the normal at the point of a quadric height field over that plane
  };

  ///@{
  /**
   * k: points in each PCA neighbourhood, the point itself included. Default 10; raise it
   * on point clouds whose noise is about their spacing (see the class warning), or set 0
   * to have it chosen from the points: the smallest of 10, 20, 40, 80 and 160 (at most
   * N / 8) whose neighbourhoods are at the median no more than 0.6
   * times as thick as wide (libcgal-demo's sphere_20k.xyz: 80, normals 45 -> 7 degrees
   * off on average; clean scans and meshes: 10). Field data `NeighborCountUsed` says
   * which.
   */
  vtkSetMacro(NeighborCount, int);
  vtkGetMacro(NeighborCount, int);
  ///@}

  ///@{
  /**
   * How the normal is fitted: QUADRIC (default) fits h = a x^2 + b xy + c y^2 + d x +
   * e y + f over the PCA plane to max(NeighborCount, 18) points and takes the fitted
   * surface's normal at the point (a 2-jet, as CGAL's jet_estimate_normals), falling
   * back to the plane where that tilts over 30 degrees from it (one-sided rims); PLANE
   * keeps the PCA plane's normal, which is the one at the neighbourhood's centroid and
   * so off on curved, unevenly sampled surfaces. Mean normal errors measured: a latitude-
   * longitude grid of a sphere (libcgal-demo's sphere926.pwn) 1.96 degrees PLANE, 0.045 QUADRIC;
   * a 16 K sphere with 50 % noise 8.0 and 4.7.
   */
  vtkSetMacro(NormalFit, int);
  vtkGetMacro(NormalFit, int);
  ///@}

  ///@{
  /**
   * k_r: the radius reaches the k_r-th nearest other point. Default 9 (covers random
   * samplings; 8 suffices for regular grids).
   */
  vtkSetMacro(RadiusNeighbor, int);
  vtkGetMacro(RadiusNeighbor, int);
  ///@}

  ///@{
  /**
   * Flip each connected component to face outward (for closed surfaces). Default on.
   */
  vtkSetMacro(OrientOutward, bool);
  vtkGetMacro(OrientOutward, bool);
  vtkBooleanMacro(OrientOutward, bool);
  ///@}

protected:
  vtkEstimateSurfels() = default;
  ~vtkEstimateSurfels() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NeighborCount = 10;
  int NormalFit = QUADRIC;
  int RadiusNeighbor = 9;
  bool OrientOutward = true;

private:
  vtkEstimateSurfels(const vtkEstimateSurfels&) = delete;
  void operator=(const vtkEstimateSurfels&) = delete;
};

#endif
