// SPDX-License-Identifier: BSD-3-Clause
// The vtkPolyData -> Core conversion as filters and writers see it: a point array one
// tuple short fails with an error naming it (instead of Core reading past its end), and
// colour arrays convert by the one rule (integer 0..255, floating 0..1, NaN -> 0; only
// 'RGB' or unsigned-char active scalars are colours). Checked through vtkSurfelGraph
// and the ascii output of vtkSurfelPLYWriter, i.e. through public classes only; faces
// include triangle strips.
#include "PipelineTestHelpers.h"

#include "vtkSurfelGraph.h"
#include "vtkSurfelPLYWriter.h"
#include "vtkSurfelSphereSource.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

using pipelinetest::ErrorLog;

namespace
{
// Three surfels on the z = 0 plane with Normals and Radius, and nothing else.
vtkSmartPointer<vtkPolyData> ThreeSurfels()
{
  auto surfels = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  surfels->SetPoints(points);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> radius;
  radius->SetName("Radius");
  for (int i = 0; i < 3; ++i)
  {
    normals->InsertNextTuple3(0, 0, 1);
    radius->InsertNextValue(0.5f);
  }
  surfels->GetPointData()->SetNormals(normals);
  surfels->GetPointData()->AddArray(radius);
  return surfels;
}

// Writes the surfels as ascii PLY; the header and the last three numbers of each vertex
// line (the colour, when there is one), or an empty header when writing failed.
struct Written
{
  std::string Header;
  std::vector<std::vector<int>> Colors;
  std::string Errors;
};

Written WriteAscii(vtkPolyData* surfels, const std::string& path)
{
  vtkNew<vtkSurfelPLYWriter> writer;
  ErrorLog errors(writer);
  writer->SetInputData(surfels);
  writer->SetFileName(path.c_str());
  writer->SetFileTypeToASCII();
  Written out;
  const int ok = writer->Write();
  out.Errors = errors.Text;
  if (!ok || !errors.Text.empty())
  {
    return out;
  }
  std::ifstream stream(path);
  const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  const std::size_t body = text.find("end_header\n");
  out.Header = text.substr(0, body);
  std::istringstream lines(text.substr(body + 11));
  std::string line;
  while (std::getline(lines, line))
  {
    std::vector<double> values;
    std::istringstream words(line);
    for (double v; words >> v;)
    {
      values.push_back(v);
    }
    out.Colors.push_back({});
    for (std::size_t i = values.size() >= 3 ? values.size() - 3 : 0; i < values.size(); ++i)
    {
      out.Colors.back().push_back(static_cast<int>(values[i]));
    }
  }
  return out;
}

bool HasColors(const Written& w)
{
  return w.Header.find("property uchar red") != std::string::npos;
}

void CheckShortNormalsNamed(const std::string& output)
{
  vtkNew<vtkSurfelSphereSource> sphere;
  sphere->SetSubdivisionLevel(2);
  sphere->Update();
  vtkNew<vtkPolyData> input;
  input->ShallowCopy(sphere->GetOutput());
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkFloatArray> shortNormals;
  shortNormals->SetName("Normals");
  shortNormals->SetNumberOfComponents(3);
  shortNormals->SetNumberOfTuples(n - 1);
  for (vtkIdType i = 0; i < n - 1; ++i)
  {
    shortNormals->SetTuple(i, input->GetPoint(i)); // radial: the sphere's own normals
  }
  input->GetPointData()->SetNormals(shortNormals);

  vtkNew<vtkSurfelGraph> graph;
  ErrorLog errors(graph);
  graph->SetInputData(input);
  graph->Update();
  CHECK(errors.Has("'Normals'"));
  CHECK(errors.Has(std::to_string(n - 1) + " tuples"));
  CHECK(errors.Has(std::to_string(n) + " points"));

  // The writer converts the whole set (ToSurfelSet) and must refuse the same input.
  const Written w = WriteAscii(input, output + "/conversion-short-normals.ply");
  CHECK(w.Errors.find("'Normals'") != std::string::npos);

  // A short Radius the same way.
  vtkNew<vtkPolyData> shortRadius;
  shortRadius->DeepCopy(ThreeSurfels());
  shortRadius->GetPointData()->GetArray("Radius")->SetNumberOfTuples(2);
  CHECK(WriteAscii(shortRadius, output + "/conversion-short-radius.ply").Errors.find("'Radius'") !=
    std::string::npos);
}

// The colours the writer puts out for three surfels that carry the array filled with
// values (one tuple a row), added under name, as the active scalars when asScalars.
// Empty rows when nothing was written; a written file without colours has no rows with
// colour either, see HasColors.
template <class Array>
Written ColorsWritten(const std::string& path, const char* name, bool asScalars,
  const std::vector<std::vector<double>>& values)
{
  auto surfels = ThreeSurfels();
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.front().size()));
  for (const auto& tuple : values)
  {
    array->InsertNextTuple(tuple.data());
  }
  if (asScalars)
  {
    surfels->GetPointData()->SetScalars(array);
  }
  else
  {
    surfels->GetPointData()->AddArray(array);
  }
  return WriteAscii(surfels, path);
}

void CheckColors(const std::string& output)
{
  using Rows = std::vector<std::vector<int>>;
  const double nan = vtkMath::Nan();

  // Integer colours are 0..255 whatever the integer type, clamped.
  Written w = ColorsWritten<vtkIntArray>(output + "/conversion-int-rgb.ply", "RGB", false,
    { { 0, 128, 255 }, { 300, -5, 7 }, { 1, 2, 3 } });
  CHECK(HasColors(w));
  CHECK(w.Colors == (Rows{ { 0, 128, 255 }, { 255, 0, 7 }, { 1, 2, 3 } }));

  // Floating-point colours are 0..1; NaN becomes 0 (casting NaN to a byte is UB).
  w = ColorsWritten<vtkFloatArray>(output + "/conversion-float-rgb.ply", "RGB", false,
    { { 0.5, nan, 1.0 }, { 2.0, -1.0, 0.0 }, { nan, nan, nan } });
  CHECK(HasColors(w));
  CHECK(w.Colors == (Rows{ { 128, 0, 255 }, { 255, 0, 0 }, { 0, 0, 0 } }));

  // A float 3-vector as active scalars is a field, not a colour: no colours written.
  w = ColorsWritten<vtkFloatArray>(output + "/conversion-vector-scalars.ply", "Velocity", true,
    { { 0.1, 0.2, 0.3 }, { 0.1, 0.2, 0.3 }, { 0.1, 0.2, 0.3 } });
  CHECK(!w.Header.empty());
  CHECK(!HasColors(w));

  // Unsigned-char active scalars are colours under any name; RGBA keeps RGB.
  w = ColorsWritten<vtkUnsignedCharArray>(output + "/conversion-uchar-scalars.ply", "Colors", true,
    { { 10, 20, 30, 255 }, { 40, 50, 60, 0 }, { 70, 80, 90, 128 } });
  CHECK(HasColors(w));
  CHECK(w.Colors == (Rows{ { 10, 20, 30 }, { 40, 50, 60 }, { 70, 80, 90 } }));
}
// Faces given as a triangle strip are written as its triangles, after the polygons (the
// writer dropped them before).
void CheckStripsWritten(const std::string& output)
{
  vtkSmartPointer<vtkPolyData> surfels = ThreeSurfels();
  surfels->GetPoints()->InsertNextPoint(1, 1, 0);
  surfels->GetPointData()->GetNormals()->InsertNextTuple3(0, 0, 1);
  surfels->GetPointData()->GetArray("Radius")->InsertNextTuple1(0.5);
  vtkNew<vtkCellArray> polys, strips;
  const vtkIdType triangle[] = { 0, 1, 3 }, strip[] = { 0, 1, 2, 3 };
  polys->InsertNextCell(3, triangle);
  strips->InsertNextCell(4, strip);
  surfels->SetPolys(polys);
  surfels->SetStrips(strips);
  const std::string path = output + "/conversion-strips.ply";
  const Written w = WriteAscii(surfels, path);
  CHECK(w.Errors.empty());
  CHECK(w.Header.find("element face 3\n") != std::string::npos);
  std::ifstream stream(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(stream, line);)
  {
    lines.push_back(line);
  }
  CHECK(lines.size() >= 3);
  if (lines.size() >= 3)
  {
    // A strip turns every other triangle back, so that all keep one orientation.
    CHECK(lines[lines.size() - 3] == "3 0 1 3");
    CHECK(lines[lines.size() - 2] == "3 0 1 2");
    CHECK(lines[lines.size() - 1] == "3 2 1 3");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::string output = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      output = argv[i + 1];
    }
  }
  CheckShortNormalsNamed(output);
  CheckColors(output);
  CheckStripsWritten(output);
  return pipelinetest::failures == 0 ? 0 : 1;
}
