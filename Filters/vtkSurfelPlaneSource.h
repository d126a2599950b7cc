// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelPlaneSource
 * @brief   surfels of a regular grid in the z = 0 plane
 *
 * The thesis' plane test surface (section 2.4): Resolution[0] x Resolution[1] surfels on
 * a grid of square cells centred at the origin, normals +z. The grid spacing is
 * Size / (max(Resolution) - 1), so the longer side is Size long (a Size x Size square
 * for equal resolutions; the thesis uses 50 x 50 and 100 x 100). Its geodesics are
 * straight segments. Perturbations and radii: see vtkAnalyticSurfelSource.
 */
#ifndef vtkSurfelPlaneSource_h
#define vtkSurfelPlaneSource_h

#include "SurfelKitFiltersModule.h"
#include "vtkAnalyticSurfelSource.h"

class SURFELKITFILTERS_EXPORT vtkSurfelPlaneSource : public vtkAnalyticSurfelSource
{
public:
  static vtkSurfelPlaneSource* New();
  vtkTypeMacro(vtkSurfelPlaneSource, vtkAnalyticSurfelSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Surfels along x and y, each at least 2. Default 50 x 50 (2,500 surfels).
   */
  vtkSetVector2Macro(Resolution, int);
  vtkGetVector2Macro(Resolution, int);
  ///@}

  ///@{
  /**
   * Length of the longer side. Default 1.
   */
  vtkSetMacro(Size, double);
  vtkGetMacro(Size, double);
  ///@}

protected:
  vtkSurfelPlaneSource() = default;
  ~vtkSurfelPlaneSource() override = default;
#ifndef __VTK_WRAP__
  void Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out) override;
#endif

  int Resolution[2] = { 50, 50 };
  double Size = 1.0;

private:
  vtkSurfelPlaneSource(const vtkSurfelPlaneSource&) = delete;
  void operator=(const vtkSurfelPlaneSource&) = delete;
};

#endif
