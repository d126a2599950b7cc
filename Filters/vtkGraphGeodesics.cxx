// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGraphGeodesics.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "common/Validate.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>

namespace
{
const char* const Who = "Graph Geodesics";
}

vtkStandardNewMacro(vtkGraphGeodesics);

vtkGraphGeodesics::vtkGraphGeodesics()
{
  this->SetNumberOfOutputPorts(2);
}

vtkGraphGeodesics::~vtkGraphGeodesics() = default;

void vtkGraphGeodesics::AddSourceId(vtkIdType id)
{
  this->SourceIds.push_back(id);
  this->Modified();
}

void vtkGraphGeodesics::RemoveAllSourceIds()
{
  if (!this->SourceIds.empty())
  {
    this->SourceIds.clear();
    this->Modified();
  }
}

void vtkGraphGeodesics::SetSourceId(vtkIdType id)
{
  this->SourceIds.assign(1, id);
  this->Modified();
}

int vtkGraphGeodesics::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* pathOutput = vtkPolyData::GetData(outputVector, 1);
  using Index = surfelkit::SurfelGraph::Index;

  try
  {
    if (this->SourceIds.empty())
    {
      throw surfelkit::Error("no SourceIds were given.");
    }
    if (!this->Graph || this->GraphInput != input || this->GraphInputTime != input->GetMTime())
    {
      this->Search.reset();
      this->Graph.reset();
      vtkSurfelKitConversion::BorrowedSurfels surfels;
      vtkSurfelKitConversion::Borrow(input, surfels);
      const std::vector<std::uint32_t> ends = vtkSurfelKitConversion::LineEdges(input);
      if (!ends.empty())
      {
        this->Graph = std::make_unique<surfelkit::SurfelGraph>(surfelkit::SurfelGraph::fromEdges(surfels.View, ends));
      }
      else
      {
        // The graph's own checks suggest its properties; this filter has none of them.
        const char* hint = "run 'Estimate Surfels' first (on a triangle mesh, 'Surfelize Mesh'), or put a 'Surfel Graph' without them before this filter";
        surfelkit::requirePoints(surfels.View, Who);
        surfelkit::requireNormals(surfels.View, Who, hint);
        surfelkit::requireRadii(surfels.View, Who, hint);
        this->Graph = std::make_unique<surfelkit::SurfelGraph>(surfelkit::SurfelGraph::build(
          surfels.View, {}, [this](double f) { this->UpdateProgress(0.5 * f); }));
        const std::string orientation = surfelkit::normalOrientationWarning(*this->Graph);
        if (!orientation.empty())
        {
          vtkWarningMacro(<< orientation); // once per graph, which is kept while the input lasts
        }
      }
      this->Search = std::make_unique<surfelkit::PointToPointSearch>(*this->Graph);
      this->GraphInput = input;
      this->GraphInputTime = input->GetMTime();
    }
    const surfelkit::SurfelGraph& graph = *this->Graph;

    std::vector<Index> sources;
    for (vtkIdType id : this->SourceIds)
    {
      surfelkit::requireVertexId(graph, id, "source");
      sources.push_back(static_cast<Index>(id));
    }
    if (this->TargetId != -1)
    {
      surfelkit::requireVertexId(graph, this->TargetId, "target");
    }

    // Output 0: the surfels with the distance field.
    output->CopyStructure(input);
    output->GetPointData()->PassData(input->GetPointData());
    output->SetLines(nullptr);
    if (!output->GetVerts() || output->GetVerts()->GetNumberOfCells() == 0)
    {
      vtkSurfelKitConversion::AddVertexCells(output);
    }
    if (this->ComputeDistanceField)
    {
      const std::vector<double> distance = surfelkit::distanceField(graph, sources);
      this->UpdateProgress(0.8);
      const vtkIdType n = static_cast<vtkIdType>(distance.size());
      vtkNew<vtkFloatArray> field;
      field->SetName("GeodesicDistance");
      field->SetNumberOfTuples(n);
      vtkNew<vtkUnsignedCharArray> reachable;
      reachable->SetName("Reachable");
      reachable->SetNumberOfTuples(n);
      vtkIdType unreachable = 0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        const bool ok = std::isfinite(distance[i]);
        unreachable += ok ? 0 : 1;
        field->SetValue(i, ok ? static_cast<float>(distance[i]) : std::numeric_limits<float>::quiet_NaN());
        reachable->SetValue(i, ok ? 1 : 0);
      }
      output->GetPointData()->AddArray(reachable);
      output->GetPointData()->SetScalars(field);
      if (unreachable > 0)
      {
        const bool given = input->GetLines() && input->GetLines()->GetNumberOfCells() > 0;
        std::string creases = " (One surface also comes apart where its normals turn by more than ";
        creases += given ? std::string("the MaxNormalAngle the Surfel Graph was built with")
                         : std::to_string(int(surfelkit::SurfelGraphOptions().MaxNormalAngle)) + " degrees";
        creases += " between neighbours where no sharp crease is seen (knife edges over 170 degrees): then ";
        creases += given ? "raise it.)" : "pass a Surfel Graph with a larger MaxNormalAngle as the input.)";
        vtkWarningMacro(<< unreachable << " of " << n
                        << " surfels are not reachable from the sources on the graph (distance NaN, Reachable 0); "
                        << "the graph has " << graph.componentCount() << " components." << creases);
      }
    }

    // Output 1: the path to the target from the nearest source.
    if (this->TargetId >= 0)
    {
      const surfelkit::GraphPath best = this->Search->find(sources, static_cast<Index>(this->TargetId));
      if (!best.Reachable)
      {
        throw surfelkit::Error("the target id " + std::to_string(this->TargetId) +
          " is not reachable from the sources: the graph has " + std::to_string(graph.componentCount()) +
          " components and the target lies in another one.");
      }
      const vtkIdType m = static_cast<vtkIdType>(best.Vertices.size());
      vtkNew<vtkPoints> points;
      points->SetDataTypeToFloat();
      points->SetNumberOfPoints(m);
      vtkNew<vtkIdTypeArray> ids;
      ids->SetName("SurfelId");
      ids->SetNumberOfTuples(m);
      vtkNew<vtkIdList> polyline;
      polyline->SetNumberOfIds(m);
      for (vtkIdType i = 0; i < m; ++i)
      {
        points->SetPoint(i, input->GetPoint(best.Vertices[i]));
        ids->SetValue(i, best.Vertices[i]);
        polyline->SetId(i, i);
      }
      vtkNew<vtkCellArray> lines;
      lines->InsertNextCell(polyline);
      pathOutput->SetPoints(points);
      pathOutput->SetLines(lines);
      pathOutput->GetPointData()->AddArray(ids);
      vtkNew<vtkDoubleArray> length;
      length->SetName("Length");
      length->InsertNextValue(best.Length);
      pathOutput->GetFieldData()->AddArray(length);
    }
  }
  catch (const std::exception& error)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(Who, error));
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGraphGeodesics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourceIds:";
  for (vtkIdType id : this->SourceIds)
  {
    os << " " << id;
  }
  os << "\n" << indent << "TargetId: " << this->TargetId << "\n";
  os << indent << "ComputeDistanceField: " << this->ComputeDistanceField << "\n";
}
