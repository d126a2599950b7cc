// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSphericalMapping
 * @brief   dense spherical mapping of a closed genus-0 surfel set (thesis 3.2)
 *
 * Maps every surfel onto the unit sphere so that normalised arc lengths match the
 * normalised geodesic distances. ReferenceCount reference surfels are picked by farthest
 * point sampling on the eSIG, and one shortest-path run per reference gives the n x N
 * geodesic distances. Method DENSE (this thesis) then: (1) places the references by
 * minimising the spherical stress with conjugate gradients, (2) starts every other surfel
 * at the interpolation of its nearest references, (3) minimises the rectangular n x N
 * stress moving the other surfels, (4) relaxes all surfels, (5) turns the solution by 90
 * degrees and relaxes again with the surfels near the poles held; steps 3-5 repeat up to
 * Iterations times or until the stress drops by less than Tolerance; (6) fits every
 * other surfel against 100 random surfels too, at distances estimated through the
 * references, kept only when it lowers the error on held-out surfels. Method
 * SQUARE_INTERPOLATED is the Elad-Kimmel baseline: step 1 on the references only, then
 * the interpolation of step 2 as the answer.
 *
 * Output port 0: the input with the point arrays `SphereCoordinates` (3 components, unit
 * vectors, double: the faces of a fold-free map can be too small for float),
 * `MappingError` (eq. 3.3: per surfel, the relative RMS mismatch of arc and geodesic
 * distance to 100 random surfels) and `Folded` (1 on the folded surfels that
 * FoldedFraction counts; over 1 % of them, a warning), and the field arrays `RMSMappingError`,
 * `Stress` (S_D of eq. 3.2, or S_C of the references for the baseline),
 * `FoldedFraction` (the share of surfels on a face turned over on the sphere when the
 * input has polygons, else the share whose eSIG neighbourhood comes out mirrored),
 * `DistanceScale` (the geodesic length that maps to half a great
 * circle: twice the mean geodesic distance) and `ReferenceIds`.
 * Output port 1: the same surfels placed on the unit sphere (normals radial, radii scaled
 * by pi / DistanceScale, the same point arrays), to look at the mapping.
 *
 * Input: a surfel set (points with `Normals` and `Radius` point arrays) of one closed
 * genus-0 surface, or a mesh of one; a mesh without those arrays (an OFF file as read)
 * gets surfels at its vertices from its faces (surfelkit::surfelsFromMesh), which output 0
 * then carries. Refused with an error that says why: an eSIG with more than one
 * connected component; when the input has polygons or triangle strips, a mesh that is not closed or whose
 * Euler characteristic V - E + F is not 2 (handles); without polygons, more than
 * max(8, N / 500) surfels on the rim of a hole (groups of 8 or more surfels around which
 * both their eSIG neighbours and the disks reaching theirs leave an angular gap of more
 * than 150 degrees: holes and open surfaces, while the tips of spikes and sharp corners
 * make smaller groups, which get a warning when there are many of them, as small holes
 * would); for the output of vtkSurfelizeMesh (its field data
 * `SurfelCount`, `EulerCharacteristic`, `MeshComponents`, `BoundaryEdges` and
 * `NonManifoldEdges`, while SurfelCount is the input's point count), the mesh it was made
 * from instead: not one closed piece of Euler characteristic 2. Handles of a point set without
 * polygons get a warning where the test of surfelkit::findLevelSetHandle sees them (the
 * distance front of one of the first six references meeting one piece of the rest in two
 * loops; also an eSIG bridge between parts that nearly touch); others show as folded
 * surfels.
 *
 * On a mesh, Dense also tries a second start (MeshStartRounds), one round of the
 * Bijective mode's fold-free map from its Tutte start, and goes on from it when its
 * stress after step 3 is already below the first result's; the result is kept where
 * its stress and held-out error end lower (the mesh start of surfelkit::sphericalMapping):
 * a start from the references alone can leave parts mirrored (bunny00 at the default
 * Seed 0: mapping error 0.197, from the mesh start 0.174). Where it is not kept it adds
 * 0.1-1.2 s on libcgal-demo's meshes (up to 37,706 vertices). Figures quoted below
 * are at Seed 1; the error moves with the seed (bunny00 Dense over Seeds 0-5:
 * 0.170-0.196).
 *
 * @sa vtkSurfelGraph vtkGraphGeodesics
 */
#ifndef vtkSphericalMapping_h
#define vtkSphericalMapping_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class SURFELKITFILTERS_EXPORT vtkSphericalMapping : public vtkPolyDataAlgorithm
{
public:
  static vtkSphericalMapping* New();
  vtkTypeMacro(vtkSphericalMapping, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of Method.
  enum Methods
  {
    DENSE = 0,              ///< rectangular n x N stress (this thesis)
    SQUARE_INTERPOLATED = 1 ///< Elad-Kimmel on the references, the rest interpolated
  };

  ///@{
  /**
   * n, the number of reference surfels picked by farthest point sampling on the eSIG
   * (default 100; clamped to the number of surfels; at least 4). Under 10, parts of the
   * map can come out mirrored: a surfel's few distances fit its mirror image almost as
   * well (4 references of a sphere lie on one great circle); the fold warning says so.
   */
  vtkSetMacro(ReferenceCount, int);
  vtkGetMacro(ReferenceCount, int);
  ///@}

  ///@{
  /**
   * Seed of the farthest point sampling's start and of the 100 random surfels of the
   * mapping error (default 0). The same seed gives the same result.
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * DENSE (default) or SQUARE_INTERPOLATED (the baseline).
   */
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * Outer iterations of steps 3-5 (default 3; 0 stops after the interpolation of step
   * 2). DENSE only.
   */
  vtkSetMacro(Iterations, int);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /**
   * Steps 3-5 stop early when an outer iteration lowers the stress by less than this
   * fraction (default 1e-4).
   */
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Fold repair after the last step (default off, both methods): reflect each mirrored
   * patch across the great circle nearest its rim, then guarded untangling passes that
   * fold no fan triangle (surfelkit::repairFolds). It lowers the folded share on limbed
   * models (bunny00 Dense n=100: faces 20.5 % -> 2.4 %) but raises the mapping error
   * (0.180 -> 0.226), and does not reach 1 %; off keeps the Elad-Kimmel baseline faithful.
   */
  vtkSetMacro(FoldRepair, bool);
  vtkGetMacro(FoldRepair, bool);
  vtkBooleanMacro(FoldRepair, bool);
  ///@}

  ///@{
  /**
   * Bijective mapping (default off; Dense, meshes only): instead of steps 3-6, a
   * fold-free start (Tutte embedding lifted to the sphere) is fitted to the same distances
   * by Gauss-Newton targets and per-vertex barrier steps that never turn a triangle over
   * (surfelkit::bijectiveSphericalMap). Faces fold only where the start crushed them
   * too small for the sign of their area to be sure (Dense n = 100, seed 1: camel 6 of
   * 19,536, bull 86 of 12,396; bunny00, armadillo, homer 0), at a higher error on limbed
   * models (bunny00 0.184 against 0.178, homer 0.194 against 0.150, camel 0.268 against
   * 0.173, bull 0.248 against 0.159). A point set without
   * polygons is refused with an error (the start and the guard need triangles).
   * FoldRepair is ignored when this is on.
   */
  vtkSetMacro(Bijective, bool);
  vtkGetMacro(Bijective, bool);
  vtkBooleanMacro(Bijective, bool);
  ///@}

  ///@{
  /**
   * Rounds of the bijective mode (default 30): each one Gauss-Newton target per vertex,
   * then guarded sweeps, at a cost proportional to the rounds. More rounds help where
   * the start crushed limbs (camel, seed 1: 0.268 with 30, 0.259 with 60) and not
   * elsewhere (homer: 0.194 with 30, 0.197 with 60).
   */
  vtkSetMacro(BijectiveRounds, int);
  vtkGetMacro(BijectiveRounds, int);
  ///@}

  ///@{
  /**
   * Rounds of the bijective map behind Dense's mesh start (default 1; 0 turns the mesh
   * start off; meshes only, see the class doc). Field data `MeshStartKept` (0 or 1) says
   * whether the result came from it. Where it is not kept it costs 0.1-1.2 s on
   * libcgal-demo's meshes and about a third of the time on a 134,000-vertex ellipsoid
   * mesh (12 s of 35 s on a loaded machine).
   */
  vtkSetMacro(MeshStartRounds, int);
  vtkGetMacro(MeshStartRounds, int);
  ///@}

protected:
  vtkSphericalMapping();
  ~vtkSphericalMapping() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Defaults are those of surfelkit::SphericalMappingOptions (the constructor copies them).
  int ReferenceCount;
  int Seed;
  int Method;
  int Iterations;
  double Tolerance;
  bool FoldRepair;
  bool Bijective;
  int BijectiveRounds;
  int MeshStartRounds;

private:
  vtkSphericalMapping(const vtkSphericalMapping&) = delete;
  void operator=(const vtkSphericalMapping&) = delete;
};

#endif
