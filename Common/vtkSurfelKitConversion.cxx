// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "common/Validate.h"
#include "io/Color.h"

#include <vtkCellArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleStrip.h>
#include <vtkUnsignedCharArray.h>

#include <cstdint>
#include <new>
#include <string>

namespace
{
// Throws when a point array does not have one tuple per point: Core reads count
// tuples through the raw pointer, so a short array would be read out of bounds.
void RequireOneTuplePerPoint(vtkDataArray* array, const char* name, vtkIdType points)
{
  if (array->GetNumberOfTuples() != points)
  {
    throw surfelkit::Error("the '" + std::string(name) + "' point array has " +
      std::to_string(array->GetNumberOfTuples()) + " tuples, but the input has " +
      std::to_string(points) + " points");
  }
}

// Float storage of a point array with the given component count: the array's own
// memory when it is already float, else a converted copy. An array with another
// component count is not the array Core wants (e.g. a 3-vector called 'Radius'), so
// it is treated as absent and the Core checks name what is missing.
const float* FloatStorage(vtkDataArray* array, const char* name, int components,
  vtkIdType points, std::vector<float>& copy)
{
  if (!array || array->GetNumberOfComponents() != components)
  {
    return nullptr;
  }
  RequireOneTuplePerPoint(array, name, points);
  if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    return f->GetPointer(0);
  }
  copy.resize(static_cast<std::size_t>(points) * components);
  for (vtkIdType i = 0; i < points; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      const double value = array->GetComponent(i, c);
      if (!surfelkit::toSingle(value, copy[i * components + c]))
      {
        throw surfelkit::Error(std::string("the '") + name + "' array holds " + surfelkit::shortNumber(value) +
          " at point " + std::to_string(i) + ", beyond single precision (+-3.4e38), which SurfelKit works in");
      }
    }
  }
  return copy.data();
}

vtkDataArray* NormalsOf(vtkPolyData* input)
{
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* normals = pd->GetArray("Normals");
  return normals ? normals : pd->GetNormals();
}

// The colour array of the data contract: the array named 'RGB', else active scalars
// only when they are unsigned char (a float 3-vector as active scalars is some field,
// not a colour). Null when there is none.
vtkDataArray* ColorsOf(vtkPolyData* input)
{
  vtkPointData* pd = input->GetPointData();
  if (vtkDataArray* rgb = pd->GetArray("RGB"))
  {
    return rgb;
  }
  vtkDataArray* scalars = pd->GetScalars();
  return scalars && scalars->GetDataType() == VTK_UNSIGNED_CHAR ? scalars : nullptr;
}

// Colours as bytes by the one Core rule (surfelkit::colorByte): integer arrays hold
// 0..255, floating-point ones 0..1; RGBA keeps RGB.
void CopyColors(vtkDataArray* rgb, vtkIdType points, std::vector<std::uint8_t>& out)
{
  const char* name = rgb->GetName() ? rgb->GetName() : "RGB";
  const int components = rgb->GetNumberOfComponents();
  if (components != 3 && components != 4)
  {
    throw surfelkit::Error("the colour point array '" + std::string(name) + "' has " +
      std::to_string(components) + " components, expected 3 (RGB) or 4 (RGBA)");
  }
  RequireOneTuplePerPoint(rgb, name, points);
  const bool unitRange = rgb->GetDataType() == VTK_FLOAT || rgb->GetDataType() == VTK_DOUBLE;
  out.resize(3 * static_cast<std::size_t>(points));
  for (vtkIdType i = 0; i < points; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * i + c] = surfelkit::colorByte(rgb->GetComponent(i, c), unitRange);
    }
  }
}
} // namespace

void vtkSurfelKitConversion::Borrow(vtkPolyData* input, BorrowedSurfels& out)
{
  out.View = surfelkit::SurfelView();
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    return;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  out.View.count = static_cast<std::size_t>(n);
  out.View.points = FloatStorage(input->GetPoints()->GetData(), "Points", 3, n, out.PointCopy);
  out.View.normals = FloatStorage(NormalsOf(input), "Normals", 3, n, out.NormalCopy);
  out.View.radii =
    FloatStorage(input->GetPointData()->GetArray("Radius"), "Radius", 1, n, out.RadiusCopy);
}

void vtkSurfelKitConversion::ToSurfelSet(vtkPolyData* input, surfelkit::SurfelSet& out)
{
  out = surfelkit::SurfelSet();
  BorrowedSurfels b;
  Borrow(input, b);
  const std::size_t n = b.View.count;
  if (n == 0)
  {
    return;
  }
  out.points.assign(b.View.points, b.View.points + 3 * n);
  if (b.View.normals)
  {
    out.normals.assign(b.View.normals, b.View.normals + 3 * n);
  }
  if (b.View.radii)
  {
    out.radii.assign(b.View.radii, b.View.radii + n);
  }
  if (vtkDataArray* rgb = ColorsOf(input))
  {
    CopyColors(rgb, static_cast<vtkIdType>(n), out.colors);
  }
  CollectFaces(input, out.faceOffsets, out.faceIndices);
  if (vtkFieldData* fd = input->GetFieldData())
  {
    for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = fd->GetArray(a);
      if (array && array->GetName() && array->GetNumberOfTuples() == 1 && array->GetNumberOfComponents() == 1)
      {
        out.fieldValues.emplace_back(array->GetName(), array->GetTuple1(0));
      }
    }
  }
}

std::vector<std::uint32_t> vtkSurfelKitConversion::LineEdges(vtkPolyData* input)
{
  std::vector<std::uint32_t> ends;
  vtkCellArray* lines = input->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    return ends;
  }
  ends.reserve(2 * lines->GetNumberOfCells());
  const vtkIdType n = input->GetNumberOfPoints();
  vtkIdType npts;
  const vtkIdType* pts;
  for (lines->InitTraversal(); lines->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      if (pts[k] < 0 || pts[k] >= n)
      {
        throw surfelkit::Error("a line cell refers to point " + std::to_string(pts[k]) + " of " + std::to_string(n) +
          " points.");
      }
    }
    for (vtkIdType k = 0; k + 1 < npts; ++k)
    {
      ends.push_back(static_cast<std::uint32_t>(pts[k]));
      ends.push_back(static_cast<std::uint32_t>(pts[k + 1]));
    }
  }
  return ends;
}

void vtkSurfelKitConversion::CollectFaces(
  vtkPolyData* input, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& indices)
{
  offsets.clear();
  indices.clear();
  vtkNew<vtkCellArray> stripTriangles;
  if (vtkCellArray* strips = input->GetStrips())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    for (strips->InitTraversal(); strips->GetNextCell(npts, pts);)
    {
      vtkTriangleStrip::DecomposeStrip(static_cast<int>(npts), pts, stripTriangles);
    }
  }
  for (vtkCellArray* cells : { input->GetPolys(), stripTriangles.Get() })
  {
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      continue;
    }
    if (offsets.empty())
    {
      offsets.push_back(0);
    }
    vtkIdType npts;
    const vtkIdType* pts;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      indices.insert(indices.end(), pts, pts + npts);
      offsets.push_back(static_cast<std::int64_t>(indices.size()));
    }
  }
}

vtkSmartPointer<vtkPolyData> vtkSurfelKitConversion::ToPolyData(const surfelkit::SurfelSet& s)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType n = static_cast<vtkIdType>(s.size());

  vtkNew<vtkFloatArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(n);
  std::copy(s.points.begin(), s.points.end(), coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  output->SetPoints(points);

  if (s.faceCount() > 0)
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(static_cast<vtkIdType>(s.faceOffsets.size()));
    std::copy(s.faceOffsets.begin(), s.faceOffsets.end(), offsets->GetPointer(0));
    connectivity->SetNumberOfTuples(static_cast<vtkIdType>(s.faceIndices.size()));
    std::copy(s.faceIndices.begin(), s.faceIndices.end(), connectivity->GetPointer(0));
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    output->SetPolys(polys);
  }
  else
  {
    AddVertexCells(output);
  }

  vtkPointData* pd = output->GetPointData();
  if (s.hasNormals())
  {
    pd->SetNormals(NewPointArray<vtkFloatArray>("Normals", 3, s.normals));
  }
  if (s.hasRadii())
  {
    pd->AddArray(NewPointArray<vtkFloatArray>("Radius", 1, s.radii));
  }
  if (s.hasColors())
  {
    pd->SetScalars(NewPointArray<vtkUnsignedCharArray>("RGB", 3, s.colors));
  }
  for (const auto& [name, value] : s.fieldValues)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->InsertNextValue(value);
    output->GetFieldData()->AddArray(array);
  }
  return output;
}

void vtkSurfelKitConversion::AddVertexCells(vtkPolyData* output)
{
  const vtkIdType n = output->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(n + 1);
  connectivity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);
}

std::string vtkSurfelKitConversion::ErrorText(const std::exception& error)
{
  if (dynamic_cast<const std::bad_alloc*>(&error))
  {
    return std::string("not enough memory for this input with these settings (") + error.what() +
      "): a smaller input, count or resolution needs less";
  }
  return error.what();
}

void vtkSurfelKitConversion::ClearOutputs(vtkInformationVector* outputVector)
{
  for (int port = 0; outputVector && port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
}

std::string vtkSurfelKitConversion::ErrorText(const char* filterName, const std::exception& error)
{
  const std::string text = ErrorText(error);
  return text.rfind(filterName, 0) == 0 ? text : std::string(filterName) + ": " + text;
}

void vtkSurfelKitConversion::RequireChoice(const char* property, int value, std::initializer_list<const char*> names)
{
  if (value >= 0 && std::size_t(value) < names.size())
  {
    return;
  }
  std::string choices;
  int index = 0;
  for (const char* name : names)
  {
    choices += (index == 0 ? "" : index + 1 == int(names.size()) ? " or " : ", ") + std::to_string(index) + " (" +
      name + ")";
    ++index;
  }
  throw surfelkit::Error(std::string(property) + " must be " + choices + ", got " + std::to_string(value));
}
