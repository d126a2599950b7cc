// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelKitConversion
 * @brief   vtkPolyData surfel sets to and from SurfelKit Core (not wrapped)
 *
 * The data contract between SurfelKit filters: a surfel set is a vtkPolyData whose
 * points are the centres (float), with one vertex cell per point, point arrays
 * `Normals` (3 floats, the active normals), `Radius` (1 float) and optionally `RGB`
 * (3 unsigned chars, the active scalars). Core algorithms see the same memory through
 * a surfelkit::SurfelView; only non-float inputs are copied.
 */
#ifndef vtkSurfelKitConversion_h
#define vtkSurfelKitConversion_h

#include "SurfelKitCommonModule.h"
#include "common/SurfelSet.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;
class vtkDataArray;

class SURFELKITCOMMON_EXPORT vtkSurfelKitConversion
{
public:
  /// A SurfelView over a vtkPolyData; owns float copies only where the input was not float.
  struct BorrowedSurfels
  {
    surfelkit::SurfelView View;
    std::vector<float> PointCopy, NormalCopy, RadiusCopy;
  };

  /// Points the view at the polydata's points, its `Normals` (or active normals) and
  /// `Radius` arrays. Missing arrays leave the view's pointer null; the Core checks
  /// (surfelkit::requireNormals ...) then name the problem.
  static void Borrow(vtkPolyData* input, BorrowedSurfels& out);

  /// A new surfel polydata from a Core set: points, vertex cells (or polygons when the
  /// set has faces), Normals, Radius and RGB arrays as present.
  static vtkSmartPointer<vtkPolyData> ToPolyData(const surfelkit::SurfelSet& surfels);

  /// Fills a Core set from a polydata (points, normals, radii, colours, polygons).
  static void ToSurfelSet(vtkPolyData* input, surfelkit::SurfelSet& out);

  /// One vertex cell per point, so that a point set renders.
  static void AddVertexCells(vtkPolyData* output);
};

#endif
