// SPDX-License-Identifier: BSD-3-Clause
// A surfel sphere, its eSIG and the graph geodesics from one surfel, in a plain VTK
// pipeline: the graph distance to the antipode is compared with the exact great-circle
// distance.
//
//   SurfelKitGeodesicsExample [output.ply]
#include "vtkGraphGeodesics.h"
#include "vtkSurfelGraph.h"
#include "vtkSurfelPLYWriter.h"
#include "vtkSurfelSphereSource.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

int main(int argc, char* argv[])
{
  vtkNew<vtkSurfelSphereSource> sphere;
  sphere->SetSubdivisionLevel(6); // 16,386 surfels on the unit sphere

  vtkNew<vtkSurfelGraph> graph;
  graph->SetInputConnection(sphere->GetOutputPort());

  // Surfel 0 sits at an octahedron vertex; find its antipode among the surfels.
  sphere->Update();
  vtkPolyData* surfels = sphere->GetOutput();
  double p0[3];
  surfels->GetPoint(0, p0);
  vtkIdType antipode = 0;
  double farthest = -1;
  for (vtkIdType i = 0; i < surfels->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surfels->GetPoint(i, p);
    const double d = std::hypot(p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]);
    if (d > farthest)
    {
      farthest = d;
      antipode = i;
    }
  }

  vtkNew<vtkGraphGeodesics> geodesics;
  geodesics->SetInputConnection(graph->GetOutputPort());
  geodesics->SetSourceId(0);
  geodesics->SetTargetId(antipode);
  geodesics->Update();

  vtkPolyData* field = geodesics->GetOutput(0);
  vtkDataArray* distance = field->GetPointData()->GetArray("GeodesicDistance");
  vtkPolyData* path = geodesics->GetOutput(1);
  vtkDataArray* length = path->GetFieldData()->GetArray("Length");
  if (!distance || !length)
  {
    std::fprintf(stderr, "the pipeline produced no geodesics\n");
    return 1;
  }
  const double graphLength = length->GetTuple1(0);
  double pa[3];
  surfels->GetPoint(antipode, pa);
  const double exact = std::acos(std::max(-1.0, std::min(1.0, p0[0] * pa[0] + p0[1] * pa[1] + p0[2] * pa[2])));
  std::printf("surfels: %lld, graph edges: %lld\n", static_cast<long long>(surfels->GetNumberOfPoints()),
    static_cast<long long>(graph->GetOutput()->GetNumberOfLines()));
  std::printf("path to the antipode: %lld surfels, length %.5f (exact %.5f, error %.2f %%)\n",
    static_cast<long long>(path->GetNumberOfPoints()), graphLength, exact, 100.0 * (graphLength - exact) / exact);
  std::printf("distance field at the antipode: %.5f\n", distance->GetTuple1(antipode));

  if (argc > 1)
  {
    vtkNew<vtkSurfelPLYWriter> writer;
    writer->SetInputConnection(geodesics->GetOutputPort(0));
    writer->SetFileName(argv[1]);
    if (!writer->Write())
    {
      return 1;
    }
    std::printf("wrote %s\n", argv[1]);
  }
  // Graph paths run along chords (shorter than arcs) with detours (longer): on this
  // sampling they stay within 5 % of the geodesic.
  const bool plausible = std::abs(graphLength - exact) < 0.05 * exact &&
    std::abs(distance->GetTuple1(antipode) - graphLength) < 1e-4;
  return plausible ? 0 : 1;
}
