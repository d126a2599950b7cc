// SPDX-License-Identifier: BSD-3-Clause
// VTK C++ pipeline: surfel sphere -> eSIG -> graph geodesics, checked against the exact
// great-circle distances, and the filters' errors on bad input.
#include "vtkGraphGeodesics.h"
#include "vtkSurfelGraph.h"
#include "vtkSurfelSphereSource.h"

#include "PipelineTestHelpers.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <cstdio>
#include <string>

using pipelinetest::ErrorLog;

int main(int, char*[])
{
  vtkNew<vtkSurfelSphereSource> sphere;
  sphere->SetSubdivisionLevel(5);
  vtkNew<vtkSurfelGraph> graph;
  graph->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkGraphGeodesics> geodesics;
  geodesics->SetInputConnection(graph->GetOutputPort());
  geodesics->SetSourceId(7);
  geodesics->SetTargetId(1234);
  geodesics->Update();

  vtkPolyData* surfels = sphere->GetOutput();
  CHECK(surfels->GetNumberOfPoints() == 4098);
  vtkPolyData* field = geodesics->GetOutput(0);
  vtkDataArray* distance = field->GetPointData()->GetArray("GeodesicDistance");
  CHECK(distance && distance->GetNumberOfTuples() == 4098);
  CHECK(field->GetNumberOfVerts() == 4098);
  CHECK(field->GetPointData()->GetArray("Radius") != nullptr);
  if (distance)
  {
    double p7[3];
    surfels->GetPoint(7, p7);
    double sum2 = 0;
    for (vtkIdType i = 0; i < 4098; ++i)
    {
      double p[3];
      surfels->GetPoint(i, p);
      const double exact = std::acos(std::max(-1.0, std::min(1.0, p[0] * p7[0] + p[1] * p7[1] + p[2] * p7[2])));
      if (exact > 1e-6)
      {
        const double e = (distance->GetTuple1(i) - exact) / exact;
        sum2 += e * e;
      }
    }
    const double rms = std::sqrt(sum2 / 4097);
    std::printf("RMS relative error of the graph distances: %.4f\n", rms);
    CHECK(rms < 0.03);
    vtkDataArray* length = geodesics->GetOutput(1)->GetFieldData()->GetArray("Length");
    CHECK(length && std::abs(length->GetTuple1(0) - distance->GetTuple1(1234)) < 1e-4);
    CHECK(geodesics->GetOutput(1)->GetNumberOfLines() == 1);
  }

  // Bad input: ids out of range, a surfel set without normals.
  {
    vtkNew<vtkGraphGeodesics> bad;
    ErrorLog log(bad);
    bad->SetInputConnection(sphere->GetOutputPort());
    bad->SetSourceId(4098);
    bad->Update();
    CHECK(log.Text.find("source id 4098 is out of range") != std::string::npos);
  }
  {
    vtkNew<vtkPolyData> bare;
    bare->SetPoints(surfels->GetPoints());
    vtkNew<vtkSurfelGraph> bad;
    ErrorLog log(bad);
    bad->SetInputData(bare);
    bad->Update();
    CHECK(log.Text.find("no 'Normals'") != std::string::npos);
    CHECK(bad->GetOutput()->GetNumberOfLines() == 0);
  }
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkSurfelGraph> bad;
    ErrorLog log(bad);
    bad->SetInputData(empty);
    bad->Update();
    CHECK(log.Text.find("no points") != std::string::npos);
  }
  // Graph Geodesics building its own graph reports the same problems, with hints that fit it.
  auto geodesicsError = [](vtkPolyData* input) {
    vtkNew<vtkGraphGeodesics> filter;
    ErrorLog log(filter);
    filter->SetInputData(input);
    filter->SetSourceId(0);
    filter->Update();
    return log.Text;
  };
  auto copyOf = [&](vtkPolyData* from) {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(from);
    return vtkSmartPointer<vtkPolyData>(copy);
  };
  {
    vtkNew<vtkPolyData> empty;
    CHECK(geodesicsError(empty).find("no points") != std::string::npos);
    auto noNormals = copyOf(surfels);
    noNormals->GetPointData()->RemoveArray("Normals");
    const std::string text = geodesicsError(noNormals);
    CHECK(text.find("no 'Normals'") != std::string::npos && text.find("Estimate Surfels") != std::string::npos);
    // Arrays of another width are not the ones asked for; the message says which are.
    auto flatNormals = copyOf(surfels);
    vtkNew<vtkFloatArray> twoComponents;
    twoComponents->SetName("Normals");
    twoComponents->SetNumberOfComponents(2);
    twoComponents->SetNumberOfTuples(flatNormals->GetNumberOfPoints());
    twoComponents->Fill(0.5);
    flatNormals->GetPointData()->RemoveArray("Normals");
    flatNormals->GetPointData()->AddArray(twoComponents);
    CHECK(geodesicsError(flatNormals).find("no 'Normals' point array of 3 components") != std::string::npos);
    auto zeroNormal = copyOf(surfels);
    zeroNormal->GetPointData()->GetArray("Normals")->SetTuple3(5, 0, 0, 0);
    CHECK(geodesicsError(zeroNormal).find("normal of point 5 is zero-length") != std::string::npos);
    auto nan = copyOf(surfels);
    nan->GetPoints()->SetPoint(9, std::nan(""), 0, 0);
    CHECK(geodesicsError(nan).find("point 9 has a NaN") != std::string::npos);
    auto duplicate = copyOf(surfels);
    double p[3];
    duplicate->GetPoint(10, p);
    duplicate->GetPoints()->SetPoint(11, p);
    CHECK(geodesicsError(duplicate).find("points 10 and 11 are duplicates") != std::string::npos);
  }
  return pipelinetest::failures == 0 ? 0 : 1;
}
