// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelizeMesh
 * @brief   turns a triangle mesh into surfels, preserving its crease and boundary edges
 *
 * The surfelizer of the thesis (4.3). Polygons are triangulated (triangle strips through
 * vtkTriangleFilter, other polygons as fans), points at the same position are welded,
 * degenerate triangles dropped and the face orientation made consistent (outward on
 * closed meshes). Boundary, non-manifold and crease edges (dihedral angle above
 * CreaseAngle) are preserved: rows of surfels run along them, placed so that no disk
 * sticks out over the edge by more than OverEdgeError. Flat vertices (within
 * FlatnessThreshold of the average plane of their triangles) get a disk in that plane;
 * the rest of every triangle is rasterised on a square lattice of LatticeSpacing (one
 * surfel per pixel, radius half the pixel diagonal), or of the spacing that yields
 * TargetCount surfels. Lengths are fractions of the bounding-box diagonal.
 *
 * In TARGET_COUNT mode, when even the coarsest lattice (radius RadiusRange[1]) gives
 * more than TargetCount (feature-heavy meshes: the crease rows and the small triangles
 * set a floor), OverEdgeError and RadiusRange[1] are relaxed by a common factor k in
 * [1, 100] that grows with the spacing (LatticeSpacing = sqrt 2 RadiusRange[1] k) until
 * the count is met; a warning names the count when even k = 100 does not reach it.
 *
 * The output is a surfel set: points with one vertex cell each, `Normals` (active),
 * `Radius` and, when the mesh has colours (point array `RGB` or unsigned-char point
 * scalars, interpolated; else the same as cell data, per face), `RGB`. Field data:
 * `LatticeSpacing`, `OverEdgeErrorUsed`, `MaxRadiusUsed` (absolute, the values used),
 * `FeatureRelaxation` (k, 1 unless relaxed), `CreaseEdges`, `BoundaryEdges`,
 * `NonManifoldEdges`, and the cleaned mesh's `EulerCharacteristic` (V - E + F) and
 * `MeshComponents`, with `SurfelCount`, the number of surfels they describe: Spherical
 * Mapping takes the mesh's topology from them (exact, where the point-set tests guess)
 * while the input still has that many points.
 * Fails with one message for a mesh without faces, NaN/Inf coordinates, a face with an
 * out-of-range vertex id or bad options.
 *
 * @sa vtkEstimateSurfels vtkTriangleFilter
 */
#ifndef vtkSurfelizeMesh_h
#define vtkSurfelizeMesh_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class SURFELKITFILTERS_EXPORT vtkSurfelizeMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfelizeMesh* New();
  vtkTypeMacro(vtkSurfelizeMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of SpacingMode.
  enum SpacingModes
  {
    SPACING = 0,     ///< LatticeSpacing as given
    TARGET_COUNT = 1 ///< the spacing that yields about TargetCount surfels
  };

  ///@{
  /**
   * theta_t: an edge whose triangles meet at a dihedral angle above this (degrees) is a
   * crease and preserved. Default 30.
   */
  vtkSetMacro(CreaseAngle, double);
  vtkGetMacro(CreaseAngle, double);
  ///@}

  ///@{
  /**
   * d_t: a vertex farther than this from the average plane of its triangles is not
   * flat (no vertex disk). A fraction of the bounding-box diagonal; default 2e-4.
   */
  vtkSetMacro(FlatnessThreshold, double);
  vtkGetMacro(FlatnessThreshold, double);
  ///@}

  ///@{
  /**
   * e_max: how far a disk may stick out over a preserved edge. A fraction of the
   * bounding-box diagonal; default 2e-4. In TARGET_COUNT mode relaxed (with
   * RadiusRange[1]) when the count cannot be met otherwise; see OverEdgeErrorUsed.
   */
  vtkSetMacro(OverEdgeError, double);
  vtkGetMacro(OverEdgeError, double);
  ///@}

  ///@{
  /**
   * [r_min, r_max]: the radius range of feature and vertex surfels. Fractions of the
   * bounding-box diagonal; default [1e-4, 1e-2].
   */
  vtkSetVector2Macro(RadiusRange, double);
  vtkGetVector2Macro(RadiusRange, double);
  ///@}

  ///@{
  /**
   * SPACING (default): rasterise with LatticeSpacing; TARGET_COUNT: find the spacing
   * that yields about TargetCount surfels.
   */
  vtkSetMacro(SpacingMode, int);
  vtkGetMacro(SpacingMode, int);
  void SetSpacingModeToSpacing() { this->SetSpacingMode(SPACING); }
  void SetSpacingModeToTargetCount() { this->SetSpacingMode(TARGET_COUNT); }
  ///@}

  ///@{
  /**
   * h: the side of a lattice pixel, a fraction of the bounding-box diagonal. Default
   * 2e-3. Used when SpacingMode is SPACING.
   */
  vtkSetMacro(LatticeSpacing, double);
  vtkGetMacro(LatticeSpacing, double);
  ///@}

  ///@{
  /**
   * The number of surfels wanted when SpacingMode is TARGET_COUNT (default 100000);
   * met within a few percent. When the lattice alone cannot reach it (the features
   * need more), OverEdgeError and RadiusRange[1] are scaled up together with the
   * spacing, by at most 100 times (field data OverEdgeErrorUsed, MaxRadiusUsed,
   * FeatureRelaxation); a warning tells when even that is not enough.
   */
  vtkSetMacro(TargetCount, vtkIdType);
  vtkGetMacro(TargetCount, vtkIdType);
  ///@}

protected:
  vtkSurfelizeMesh() = default;
  ~vtkSurfelizeMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CreaseAngle = 30.0;
  double FlatnessThreshold = 2.0e-4;
  double OverEdgeError = 2.0e-4;
  double RadiusRange[2] = { 1.0e-4, 1.0e-2 };
  int SpacingMode = SPACING;
  double LatticeSpacing = 2.0e-3;
  vtkIdType TargetCount = 100000;

private:
  vtkSurfelizeMesh(const vtkSurfelizeMesh&) = delete;
  void operator=(const vtkSurfelizeMesh&) = delete;
};

#endif
