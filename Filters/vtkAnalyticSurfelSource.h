// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAnalyticSurfelSource
 * @brief   abstract base of the analytic surfel test surfaces (sphere, plane, cylinder)
 *
 * The test surfaces of thesis section 2.4 have exact geodesics and carry the thesis'
 * perturbations, which this base class holds for all of them: NoiseLevel shifts each
 * surfel along its normal by U[-1, 1] * NoiseLevel / 100 * r, NormalJitter tilts each
 * normal by up to that many degrees about a uniform azimuth, OutlierFraction appends that
 * fraction of extra surfels copied from random ones and shifted along the normal by
 * U[-2r, 2r]. Everything is drawn from Seed, so a seed always gives the same output.
 *
 * Each surfel's radius is the largest distance to its neighbours in the generating
 * triangulation, so disks reach their neighbours' centres and overlap without holes.
 * The output is a surfel set: float points, one vertex cell per point, point arrays
 * `Normals` (active normals) and `Radius`.
 *
 * @sa vtkSurfelSphereSource vtkSurfelPlaneSource vtkSurfelCylinderSource
 */
#ifndef vtkAnalyticSurfelSource_h
#define vtkAnalyticSurfelSource_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#ifndef __VTK_WRAP__
namespace surfelkit
{
struct SurfelSet;
struct SurfacePerturbation;
}
#endif

class SURFELKITFILTERS_EXPORT vtkAnalyticSurfelSource : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkAnalyticSurfelSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Noise along the normals in percent of each surfel's radius: 50 shifts by up to r / 2
   * (thesis: 0, 50, 100). Default 0.
   */
  vtkSetMacro(NoiseLevel, double);
  vtkGetMacro(NoiseLevel, double);
  ///@}

  ///@{
  /**
   * Largest tilt of the normals in degrees (thesis: 10). Default 0.
   */
  vtkSetMacro(NormalJitter, double);
  vtkGetMacro(NormalJitter, double);
  ///@}

  ///@{
  /**
   * Extra outlier surfels as a fraction of the surfel count (0.05 adds 5 %). Default 0.
   */
  vtkSetMacro(OutlierFraction, double);
  vtkGetMacro(OutlierFraction, double);
  ///@}

  ///@{
  /**
   * Seed of all random perturbations. Default 0.
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

protected:
  vtkAnalyticSurfelSource();
  ~vtkAnalyticSurfelSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

#ifndef __VTK_WRAP__
  /// Makes the surface; throws surfelkit::Error for bad parameters.
  virtual void Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out) = 0;
#endif

  double NoiseLevel = 0.0;
  double NormalJitter = 0.0;
  double OutlierFraction = 0.0;
  int Seed = 0;

private:
  vtkAnalyticSurfelSource(const vtkAnalyticSurfelSource&) = delete;
  void operator=(const vtkAnalyticSurfelSource&) = delete;
};

#endif
