// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelSphereSource
 * @brief   surfels of a sphere: a Loop-subdivided octahedron projected onto it
 *
 * The thesis' sphere test surface (section 2.4): an octahedron subdivided
 * SubdivisionLevel times with Loop's scheme, each step projected onto the sphere of
 * Radius about the origin, giving 4 * 4^level + 2 surfels (levels 3 to 7: 258, 1,026,
 * 4,098, 16,386, 65,538) with radial normals. Its geodesics are great-circle arcs.
 * Perturbations and radii: see vtkAnalyticSurfelSource.
 */
#ifndef vtkSurfelSphereSource_h
#define vtkSurfelSphereSource_h

#include "SurfelKitFiltersModule.h"
#include "vtkAnalyticSurfelSource.h"

class SURFELKITFILTERS_EXPORT vtkSurfelSphereSource : public vtkAnalyticSurfelSource
{
public:
  static vtkSurfelSphereSource* New();
  vtkTypeMacro(vtkSurfelSphereSource, vtkAnalyticSurfelSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of subdivisions of the octahedron, 0 to 9. Default 5 (4,098 surfels, the
   * thesis' Table 2.2 sphere); 9 gives 1,048,578.
   */
  vtkSetMacro(SubdivisionLevel, int);
  vtkGetMacro(SubdivisionLevel, int);
  ///@}

  ///@{
  /**
   * Sphere radius. Default 1.
   */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

protected:
  vtkSurfelSphereSource() = default;
  ~vtkSurfelSphereSource() override = default;
#ifndef __VTK_WRAP__
  void Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out) override;
#endif

  int SubdivisionLevel = 5;
  double Radius = 1.0;

private:
  vtkSurfelSphereSource(const vtkSurfelSphereSource&) = delete;
  void operator=(const vtkSurfelSphereSource&) = delete;
};

#endif
