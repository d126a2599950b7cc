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

#include <cstdint>
#include <exception>
#include <initializer_list>
#include <string>
#include <vector>

class vtkInformationVector;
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
  /// `Radius` arrays. Missing arrays (or ones with another component count) leave the
  /// view's pointer null; the Core checks (surfelkit::requireNormals ...) then name the
  /// problem. Throws surfelkit::Error naming the array and both counts when an array
  /// does not have one tuple per point, since Core would read past its end.
  static void Borrow(vtkPolyData* input, BorrowedSurfels& out);

  /// A new surfel polydata from a Core set: points, vertex cells (or polygons when the
  /// set has faces), Normals, Radius and RGB arrays as present, and one double field
  /// array per field value.
  static vtkSmartPointer<vtkPolyData> ToPolyData(const surfelkit::SurfelSet& surfels);

  /// The polygons of a polydata as Core's face lists (offsets: one more than faces),
  /// followed by its triangle strips cut into triangles; both empty when it has none.
  static void CollectFaces(
    vtkPolyData* input, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& indices);

  /// The undirected edges (pairs of point ids, end to end) of a polydata's line cells,
  /// e.g. the eSIG a Surfel Graph outputs; empty when it has none. Throws
  /// surfelkit::Error for a line cell that refers to a point out of range.
  static std::vector<std::uint32_t> LineEdges(vtkPolyData* input);

  /// Fills a Core set from a polydata (points, normals, radii, colours, the faces of
  /// CollectFaces, and field arrays of one value as field values).
  /// Colours come from the array named `RGB`, else from unsigned-char active scalars
  /// (never from other active scalars, which are data, not colours): integer arrays as
  /// 0..255, floating-point ones as 0..1, clamped, NaN as 0. Throws surfelkit::Error
  /// as Borrow does, and for a colour array of the wrong shape.
  static void ToSurfelSet(vtkPolyData* input, surfelkit::SurfelSet& out);

  /// A named point array holding a copy of values (components per tuple), converted
  /// to the array's value type.
  template <class Array, class Value>
  static vtkSmartPointer<Array> NewPointArray(const char* name, int components, const std::vector<Value>& values)
  {
    auto array = vtkSmartPointer<Array>::New();
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    return array;
  }

  /// One vertex cell per point, so that a point set renders.
  static void AddVertexCells(vtkPolyData* output);

  /// What an algorithm reports for an exception from Core or the conversion, so that
  /// none escapes into ParaView (which aborts on it): a Core error's own words, or for
  /// an allocation that failed (std::bad_alloc) that the input and settings need more
  /// memory than there is.
  static std::string ErrorText(const std::exception& error);

  /// The same, prefixed with the filter's name unless Core's input checks already named it.
  static std::string ErrorText(const char* filterName, const std::exception& error);

  /// Empties every output of a failed request (points, cells, arrays, field data), so
  /// that nothing downstream reads a half-made result or the field data VTK passed on
  /// from the input as a sign of success.
  static void ClearOutputs(vtkInformationVector* outputVector);

  /// Throws surfelkit::Error "property must be 0 (a), 1 (b) or 2 (c), got v" unless
  /// 0 <= value < names.size(): enumerations are checked, not clamped to an end.
  static void RequireChoice(const char* property, int value, std::initializer_list<const char*> names);
};

#endif
