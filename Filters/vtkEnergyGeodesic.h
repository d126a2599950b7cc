// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEnergyGeodesic
 * @brief   accurate geodesics between surfels: energy-minimising piecewise-linear paths
 *
 * Computes the geodesic between two surfels of the input (thesis section 2.4). The eSIG
 * shortest path is the initial path; its interior points then move to minimise
 *
 *   E(P) = sum |v_{i+1} - v_i|^2 + Alpha sum d^2(v_i) + Beta sum d^4(m_i) / |v_{i+1} - v_i|^2
 *
 * where d is the distance to the surface model (SurfaceModel: the nearest surfel disk,
 * or the MLS surface) and m_i are the segment midpoints, by Polak-Ribiere conjugate
 * gradients. Control points are added at midpoints where the path turns by more than
 * CurvatureThreshold or a midpoint lies farther from the surface than DistanceThreshold
 * standard deviations above the mean. Method Hofer-Pottmann runs the baseline of Hofer
 * and Pottmann on the MLS surface from the same initial path instead.
 *
 * One pair (StartId, EndId) or a batch (AddIdPair; a non-empty batch replaces
 * StartId/EndId). The surface model is built once per update and shared by the pairs,
 * which run on every core (but for the MLS model on noisy input); a single pair shares
 * its energy evaluations among up to 4 cores instead. The results are the same as one
 * pair after another on one thread.
 *
 * Output port 0: one polyline per pair (in order), with the field arrays `Length` and
 * `InitialLength` (one tuple per pair) and the cell arrays `Length`, `InitialLength`,
 * `Iterations`, `Converged`, `LeftSurface`, `StartId` and `EndId`. `LeftSurface` is 1
 * where the minimised path crossed a gap between two sheets whose disks overlap (lips,
 * a flap lying on the surface) and was minimised again in pieces between eSIG path
 * vertices (Surfels model only). A path more than 1.5 times as long as its eSIG path has
 * been led off the surface (the MLS model on sparse input did so); a warning names how
 * many and the worst pair.
 * Output port 1: the eSIG initial paths as polylines, with `Length` as field and cell
 * array.
 *
 * Input: a surfel set (points with `Normals` and `Radius` point arrays). Ids out of
 * range, start and end in different components of the eSIG, an empty input or missing
 * normals or radii are errors.
 *
 * @sa vtkGraphGeodesics vtkSurfelGraph
 */
#ifndef vtkEnergyGeodesic_h
#define vtkEnergyGeodesic_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <vector>

class SURFELKITFILTERS_EXPORT vtkEnergyGeodesic : public vtkPolyDataAlgorithm
{
public:
  static vtkEnergyGeodesic* New();
  vtkTypeMacro(vtkEnergyGeodesic, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of SurfaceModel.
  enum SurfaceModels
  {
    SURFELS = 0, ///< distance to the nearest surfel disk
    MLS = 1      ///< distance to the MLS projection
  };

  /// Values of Method.
  enum Methods
  {
    ENERGY = 0,        ///< energy minimisation (this thesis)
    HOFER_POTTMANN = 1 ///< the Hofer-Pottmann baseline on the MLS surface
  };

  /// Values of MlsFit.
  enum MlsFits
  {
    MLS_SPHERE = 0, ///< algebraic sphere fit (APSS): follows curvature
    MLS_PLANE = 1   ///< weighted-average plane (Alexa et al.): the thesis-era operator
  };

  ///@{
  /**
   * Point ids of the start and end surfel (defaults 0 and 1). Used when no id pairs
   * are given.
   */
  vtkSetMacro(StartId, vtkIdType);
  vtkGetMacro(StartId, vtkIdType);
  vtkSetMacro(EndId, vtkIdType);
  vtkGetMacro(EndId, vtkIdType);
  ///@}

  ///@{
  /**
   * A batch of (start, end) pairs, one output polyline each, kept as one flat list
   * s0 e0 s1 e1 ...; when non-empty it replaces StartId/EndId. AddIdPairId appends one
   * id (ParaView's IdPairs property sets the list that way, so that an unpaired last id
   * reaches the filter, which refuses a list of odd length instead of dropping it).
   */
  void AddIdPair(vtkIdType start, vtkIdType end);
  void AddIdPairId(vtkIdType id);
  void RemoveAllIdPairs();
  int GetNumberOfIdPairs() const { return static_cast<int>(this->IdPairs.size() / 2); }
  ///@}

  ///@{
  /**
   * alpha: weight of the squared distances of the path points to the surface
   * (thesis: 0.7). Above 1000 (Alpha or Beta) the filter warns: a stiff penalty holds
   * the path near where it starts and it comes out long (sphere: EG 0.15 % at
   * 3,000, 12 % at 10^6); PenaltyRounds is the way to end on the surface.
   */
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /**
   * beta: weight of the midpoint term d^4(m_i) / |v_{i+1} - v_i|^2 (thesis: 0.7).
   */
  vtkSetMacro(Beta, double);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /**
   * The surface the distance d refers to: SURFELS (nearest surfel disk, default) or
   * MLS (the moving-least-squares projection). Ignored by HOFER_POTTMANN, which always
   * works on the MLS surface. MLS costs 3-45 times more per path than SURFELS on clean
   * input and 4-21 times more on input measured noisy (BenchEnergyGeodesics; its noisy
   * 65 K-surfel spheres: 0.18-0.20 s per path on average; 6.8 s for one path on
   * libcgal-demo's 3,288-point blobby.xyz, 0.9 s there without MultiResolution). On noisy input the surfels are moved
   * onto the averaging surface as the paths reach them, not all before the first: set-up
   * and first path 2.2 s on a 262 K noisy sphere, 5.4 s on 1 M (moving them all first
   * took 9.8 and 42 s). On those rows it is also the more accurate model on
   * planes and cylinders (EG 0.010-0.134 % against 0.016-0.264 %).
   */
  vtkSetMacro(SurfaceModel, int);
  vtkGetMacro(SurfaceModel, int);
  ///@}

  ///@{
  /**
   * ENERGY (default) or HOFER_POTTMANN (the baseline).
   */
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * Stop when the relative change of the energy (Hofer-Pottmann: of the length) falls
   * below this (default 1e-7).
   */
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Cap on conjugate-gradient iterations (Hofer-Pottmann: sweeps), default 500.
   */
  vtkSetMacro(MaxIterations, int);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * Degrees: a sharper turn of the path at a vertex adds control points at the
   * midpoints beside it; the multi-resolution rounds split a segment when its length
   * times the path's curvature (measured over two mean surfel radii) exceeds it
   * (default 0.5).
   */
  vtkSetMacro(CurvatureThreshold, double);
  vtkGetMacro(CurvatureThreshold, double);
  ///@}

  ///@{
  /**
   * k: a midpoint farther from the surface than mean + k * standard deviation of the
   * midpoint distances gets a control point (default 1).
   */
  vtkSetMacro(DistanceThreshold, double);
  vtkGetMacro(DistanceThreshold, double);
  ///@}

  ///@{
  /**
   * Thesis 2.4.4: minimise, add control points where the path curves, minimise again,
   * up to MaxRefinements rounds; a finer path is kept only while it does not start to
   * follow surfel noise (default on).
   */
  vtkSetMacro(MultiResolution, bool);
  vtkGetMacro(MultiResolution, bool);
  vtkBooleanMacro(MultiResolution, bool);
  ///@}

  ///@{
  /**
   * Up-sampling rounds of the multi-resolution scheme (default 6).
   */
  vtkSetMacro(MaxRefinements, int);
  vtkGetMacro(MaxRefinements, int);
  ///@}

  ///@{
  /**
   * MLS bandwidth h as a multiple of the mean surfel radius (default 2). Energy on the
   * MLS model fits it to the noise-averaged surfels on input measured noisy
   * (NoiseThreshold).
   */
  vtkSetMacro(MlsBandwidth, double);
  vtkGetMacro(MlsBandwidth, double);
  ///@}

  ///@{
  /**
   * The local fit of the MLS projection (SurfaceModel MLS and Hofer-Pottmann):
   * MLS_SPHERE (default; an algebraic sphere, which stays on curved surfaces) or
   * MLS_PLANE (the weighted-average plane, which shrinks them by about h^2 k / 2).
   */
  vtkSetMacro(MlsFit, int);
  vtkGetMacro(MlsFit, int);
  ///@}

  ///@{
  /**
   * Method Energy: the noise level of the input is measured (the median distance of the
   * surfel centres to the MLS surface, in mean surfel radii; ~0 on clean data, up to
   * ~0.13 on coarse meshes, ~0.24 and ~0.48 for offsets uniform in [-r/2, r/2] and
   * [-r, r]). Above NoiseThreshold (default 0.15), on SurfaceModel Surfels the disks are
   * moved onto an MLS surface wide enough to average the noise and the path, endpoints
   * included, runs there (a disk it would move farther than the limit below stays); on
   * SurfaceModel MLS the MLS surface is fitted to the surfels moved onto it, leaving out
   * those it would move farther than noise could have put them (outliers, a second
   * layer of a scan). That limit is 8 noise levels where the
   * surfels' shifts look like noise alone, 3 where the averaging also moves the surface
   * (coarse models whose relief reads as noise). Negative: never.
   */
  vtkSetMacro(NoiseThreshold, double);
  vtkGetMacro(NoiseThreshold, double);
  ///@}

  ///@{
  /**
   * Bandwidth of that noise averaging (the MLS surface the disks or surfels move onto) as
   * a multiple of the mean surfel radius; 0 (default) chooses it from the measured noise
   * level (9 sqrt(level), at least 2).
   */
  vtkSetMacro(NoiseBandwidth, double);
  vtkGetMacro(NoiseBandwidth, double);
  ///@}

  ///@{
  /**
   * SurfaceModel Surfels: bend each disk into a spherical cap of the smaller principal
   * curvature its neighbours' normals show (0 at saddles and on cylinders), so that
   * paths do not ride outside convex surfaces on flat tangent disks (default on). Turn
   * it off for surfels made from a triangle mesh (SurfelizeMesh): their disks lie in
   * the flat faces, and caps bent by the normals across a crease dip under it (CGAL's
   * bull and camel at the surfelizer's default spacing, RMS error against the exact
   * polyhedral geodesics curved / flat: bull 0.305 / 0.238 %, camel 0.312 / 0.217 %).
   */
  vtkSetMacro(CurvedDisks, bool);
  vtkGetMacro(CurvedDisks, bool);
  vtkBooleanMacro(CurvedDisks, bool);
  ///@}

  ///@{
  /**
   * Method Energy, penalty continuation: after the multi-resolution scheme Alpha and Beta
   * are multiplied by PenaltyGrowth PenaltyRounds times and the path is re-minimised from
   * where it is each time. At the thesis' Alpha a path bent by curvature k with control
   * point spacing h sinks about h^2 k / Alpha below the surface and comes out short by
   * about (h k)^2 / Alpha; the stiffer penalty puts it on the surface. Default 2 rounds
   * of growth 10; 0: off.
   */
  vtkSetMacro(PenaltyRounds, int);
  vtkGetMacro(PenaltyRounds, int);
  vtkSetMacro(PenaltyGrowth, double);
  vtkGetMacro(PenaltyGrowth, double);
  ///@}

protected:
  vtkEnergyGeodesic();
  ~vtkEnergyGeodesic() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType StartId = 0;
  vtkIdType EndId = 1;
  std::vector<vtkIdType> IdPairs; // start, end, start, end, ...
  // Defaults are those of surfelkit::GeodesicOptions (the constructor copies them).
  double Alpha;
  double Beta;
  int SurfaceModel;
  int Method;
  double Tolerance;
  int MaxIterations;
  double CurvatureThreshold;
  double DistanceThreshold;
  bool MultiResolution;
  int MaxRefinements;
  double MlsBandwidth;
  int MlsFit;
  double NoiseThreshold;
  double NoiseBandwidth;
  bool CurvedDisks;
  int PenaltyRounds;
  double PenaltyGrowth;

private:
  vtkEnergyGeodesic(const vtkEnergyGeodesic&) = delete;
  void operator=(const vtkEnergyGeodesic&) = delete;
};

#endif
