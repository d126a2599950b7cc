// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelKitConversion.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

namespace
{
// Float storage of a tuple array with the given component count: the array's own
// memory when it is already float, else a converted copy.
const float* FloatStorage(vtkDataArray* array, int components, std::vector<float>& copy)
{
  if (!array || array->GetNumberOfComponents() != components)
  {
    return nullptr;
  }
  if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    return f->GetPointer(0);
  }
  const vtkIdType n = array->GetNumberOfTuples();
  copy.resize(static_cast<std::size_t>(n) * components);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      copy[i * components + c] = static_cast<float>(array->GetComponent(i, c));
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
} // namespace

void vtkSurfelKitConversion::Borrow(vtkPolyData* input, BorrowedSurfels& out)
{
  out.View = surfelkit::SurfelView();
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    return;
  }
  out.View.count = static_cast<std::size_t>(input->GetNumberOfPoints());
  out.View.points = FloatStorage(input->GetPoints()->GetData(), 3, out.PointCopy);
  out.View.normals = FloatStorage(NormalsOf(input), 3, out.NormalCopy);
  out.View.radii = FloatStorage(input->GetPointData()->GetArray("Radius"), 1, out.RadiusCopy);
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
  vtkDataArray* rgb = input->GetPointData()->GetArray("RGB");
  if (!rgb)
  {
    rgb = input->GetPointData()->GetScalars();
  }
  if (rgb && rgb->GetNumberOfComponents() >= 3 && rgb->GetNumberOfTuples() == static_cast<vtkIdType>(n))
  {
    out.colors.resize(3 * n);
    const bool isChar = rgb->GetDataType() == VTK_UNSIGNED_CHAR;
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        double v = rgb->GetComponent(static_cast<vtkIdType>(i), c);
        if (!isChar)
        {
          v *= 255.0; // float colours are taken to be in [0, 1]
        }
        out.colors[3 * i + c] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v + 0.5));
      }
    }
  }
  vtkCellArray* polys = input->GetPolys();
  if (polys && polys->GetNumberOfCells() > 0)
  {
    out.faceOffsets.reserve(polys->GetNumberOfCells() + 1);
    out.faceOffsets.push_back(0);
    vtkIdType npts;
    const vtkIdType* pts;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      out.faceIndices.insert(out.faceIndices.end(), pts, pts + npts);
      out.faceOffsets.push_back(static_cast<std::int64_t>(out.faceIndices.size()));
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
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    std::copy(s.normals.begin(), s.normals.end(), normals->GetPointer(0));
    pd->SetNormals(normals);
  }
  if (s.hasRadii())
  {
    vtkNew<vtkFloatArray> radius;
    radius->SetName("Radius");
    radius->SetNumberOfTuples(n);
    std::copy(s.radii.begin(), s.radii.end(), radius->GetPointer(0));
    pd->AddArray(radius);
  }
  if (s.hasColors())
  {
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("RGB");
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(n);
    std::copy(s.colors.begin(), s.colors.end(), rgb->GetPointer(0));
    pd->SetScalars(rgb);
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
