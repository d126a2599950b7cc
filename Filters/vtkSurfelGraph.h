// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelGraph
 * @brief   extended sphere-of-influence graph (eSIG) of a surfel set
 *
 * Builds the eSIG of thesis section 2.3.1 over the input surfels: every surfel gets a
 * sphere of influence whose radius is the distance to its k-th nearest neighbour or, with
 * UseSurfelRadius, the larger of that and its own `Radius`. Two surfels are joined when
 * their spheres meet and (with UseNormals) their normals differ by less than
 * MaxNormalAngle, or more but they lie on the two faces of a sharp crease
 * (JoinSharpCreases); each surfel then drops its edges longer than Q3 + IQRFactor * IQR
 * of its own edge lengths (PruneLongEdges).
 *
 * The output keeps the input points and point arrays and replaces the cells by one line
 * per edge, with the cell array `EdgeLength`. Field data `VertexCount`, `EdgeCount` and
 * `ComponentCount` describe the graph; more than one component means geodesics between
 * components do not exist (a warning says so). The normal test needs consistently
 * oriented normals: when more than 2 % of the surfel pairs whose spheres meet lie side by
 * side with opposite normals, a warning says the normals look flipped (consistent input
 * measures under 1 %; see surfelkit::normalOrientationWarning). The filters that build
 * the graph inside (Graph Geodesics, Energy Geodesic, Spherical Mapping, GDM) warn alike.
 *
 * Input: a surfel set (points with `Normals` and `Radius` point arrays, as made by the
 * SurfelKit readers, sources or vtkEstimateSurfels). With UseSurfelRadius, radii whose
 * median exceeds 50 times the k-th neighbour distance are refused (real surfel sets stay
 * under about 11): such spheres join surfels across the surface. Points scaled without
 * their radii (ParaView's Transform) give that.
 *
 * @sa vtkGraphGeodesics vtkEstimateSurfels
 */
#ifndef vtkSurfelGraph_h
#define vtkSurfelGraph_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class SURFELKITFILTERS_EXPORT vtkSurfelGraph : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfelGraph* New();
  vtkTypeMacro(vtkSurfelGraph, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * k: the sphere of influence reaches the k-th nearest neighbour (thesis: 4).
   */
  vtkSetMacro(NeighborCount, int);
  vtkGetMacro(NeighborCount, int);
  ///@}

  ///@{
  /**
   * Grow each sphere of influence to at least the surfel radius (default on).
   */
  vtkSetMacro(UseSurfelRadius, bool);
  vtkGetMacro(UseSurfelRadius, bool);
  vtkBooleanMacro(UseSurfelRadius, bool);
  ///@}

  ///@{
  /**
   * Reject edges whose surfel normals differ by MaxNormalAngle or more (default on).
   */
  vtkSetMacro(UseNormals, bool);
  vtkGetMacro(UseNormals, bool);
  vtkBooleanMacro(UseNormals, bool);
  ///@}

  ///@{
  /**
   * theta_t in degrees, slightly more than a right angle (default 100).
   */
  vtkSetMacro(MaxNormalAngle, double);
  vtkGetMacro(MaxNormalAngle, double);
  ///@}

  ///@{
  /**
   * Margin in degrees of the chord tilt test (default 45; 90 turns it off): with
   * UseNormals, an edge is dropped when its chord leaves the two surfels' mean tangent
   * plane by more than half their normal angle plus this. A crease tilts a chord by at
   * most half the normal angle; steeper chords join sheets stacked along their normals
   * (a flap over the surface, lips), which the normal test lets through.
   */
  vtkSetMacro(MaxChordTilt, double);
  vtkGetMacro(MaxChordTilt, double);
  ///@}

  ///@{
  /**
   * Keep pairs whose normals differ by more than MaxNormalAngle when they lie on the two
   * faces of a sharp crease (default on; not in the thesis): the offsets along the two
   * normals have opposite signs (convex or concave), each surfel lies within its sphere
   * of influence of the line where the two tangent planes meet, the normals are at most
   * 170 degrees apart, and each surfel is flat on its own side (two or more of its
   * NeighborCount nearest have normals within 30 degrees of its own, and the chords to
   * them lie within 11.5 degrees of its tangent plane), which noisy normals are not.
   * Without it a surfelized tetrahedron (normals turning by 109 degrees) falls apart into
   * its four faces; the two sides of a thin plate, whose planes meet far off if at all,
   * stay apart either way.
   */
  vtkSetMacro(JoinSharpCreases, bool);
  vtkGetMacro(JoinSharpCreases, bool);
  vtkBooleanMacro(JoinSharpCreases, bool);
  ///@}

  ///@{
  /**
   * Per-surfel statistical pruning of long edges (default on).
   */
  vtkSetMacro(PruneLongEdges, bool);
  vtkGetMacro(PruneLongEdges, bool);
  vtkBooleanMacro(PruneLongEdges, bool);
  ///@}

  ///@{
  /**
   * f in the pruning threshold Q3 + f * (Q3 - Q1) (thesis: 1).
   */
  vtkSetMacro(IQRFactor, double);
  vtkGetMacro(IQRFactor, double);
  ///@}

protected:
  vtkSurfelGraph() = default;
  ~vtkSurfelGraph() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NeighborCount = 4;
  bool UseSurfelRadius = true;
  bool UseNormals = true;
  double MaxNormalAngle = 100.0;
  double MaxChordTilt = 45.0;
  bool JoinSharpCreases = true;
  bool PruneLongEdges = true;
  double IQRFactor = 1.0;

private:
  vtkSurfelGraph(const vtkSurfelGraph&) = delete;
  void operator=(const vtkSurfelGraph&) = delete;
};

#endif
