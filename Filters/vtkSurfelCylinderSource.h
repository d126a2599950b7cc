// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelCylinderSource
 * @brief   surfels of an open cylinder about the z axis
 *
 * The thesis' cylinder test surface (section 2.4): ResolutionAround equal angles times
 * ResolutionAlong equidistant rings over z in [-Height / 2, Height / 2], outward normals,
 * no caps. The defaults are Table 2.2's cylinder (50 m x 50 m, 122 x 41 = 5,002 surfels,
 * nearly square cells); Table 2.4's is 30 m x 30 m with 201 x 60 = 12,060 surfels.
 * Its geodesics are straight lines on the unrolled cylinder, the shorter way round.
 * Perturbations and radii: see vtkAnalyticSurfelSource.
 */
#ifndef vtkSurfelCylinderSource_h
#define vtkSurfelCylinderSource_h

#include "SurfelKitFiltersModule.h"
#include "vtkAnalyticSurfelSource.h"

class SURFELKITFILTERS_EXPORT vtkSurfelCylinderSource : public vtkAnalyticSurfelSource
{
public:
  static vtkSurfelCylinderSource* New();
  vtkTypeMacro(vtkSurfelCylinderSource, vtkAnalyticSurfelSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Surfels around each ring, at least 3. Default 122.
   */
  vtkSetMacro(ResolutionAround, int);
  vtkGetMacro(ResolutionAround, int);
  ///@}

  ///@{
  /**
   * Rings along the axis, at least 2. Default 41.
   */
  vtkSetMacro(ResolutionAlong, int);
  vtkGetMacro(ResolutionAlong, int);
  ///@}

  ///@{
  /**
   * Cylinder diameter. Default 50.
   */
  vtkSetMacro(Diameter, double);
  vtkGetMacro(Diameter, double);
  ///@}

  ///@{
  /**
   * Cylinder height. Default 50.
   */
  vtkSetMacro(Height, double);
  vtkGetMacro(Height, double);
  ///@}

protected:
  vtkSurfelCylinderSource() = default;
  ~vtkSurfelCylinderSource() override = default;
#ifndef __VTK_WRAP__
  void Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out) override;
#endif

  int ResolutionAround = 122;
  int ResolutionAlong = 41;
  double Diameter = 50.0;
  double Height = 50.0;

private:
  vtkSurfelCylinderSource(const vtkSurfelCylinderSource&) = delete;
  void operator=(const vtkSurfelCylinderSource&) = delete;
};

#endif
