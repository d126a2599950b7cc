// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelGraph.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "graph/SurfelGraph.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkNew.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSurfelGraph);

int vtkSurfelGraph::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  vtkSurfelKitConversion::BorrowedSurfels surfels;
  surfelkit::SurfelGraphOptions options;
  options.NeighborCount = this->NeighborCount;
  options.UseSurfelRadius = this->UseSurfelRadius;
  options.UseNormals = this->UseNormals;
  options.MaxNormalAngle = this->MaxNormalAngle;
  options.MaxChordTilt = this->MaxChordTilt;
  options.JoinSharpCreases = this->JoinSharpCreases;
  options.PruneLongEdges = this->PruneLongEdges;
  options.IQRFactor = this->IQRFactor;

  try
  {
    vtkSurfelKitConversion::Borrow(input, surfels);
    const auto graph = surfelkit::SurfelGraph::build(
      surfels.View, options, [this](double f) { this->UpdateProgress(0.9 * f); });

    const vtkIdType edges = static_cast<vtkIdType>(graph.edgeCount());
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(edges + 1);
    connectivity->SetNumberOfTuples(2 * edges);
    vtkNew<vtkFloatArray> edgeLength;
    edgeLength->SetName("EdgeLength");
    edgeLength->SetNumberOfTuples(edges);
    vtkIdType e = 0;
    graph.forEachEdge([&](surfelkit::SurfelGraph::Index a, surfelkit::SurfelGraph::Index b, float length) {
      offsets->SetValue(e, 2 * e);
      connectivity->SetValue(2 * e, a);
      connectivity->SetValue(2 * e + 1, b);
      edgeLength->SetValue(e++, length);
    });
    offsets->SetValue(edges, 2 * edges);
    vtkNew<vtkCellArray> lines;
    lines->SetData(offsets, connectivity);

    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
    output->SetLines(lines);
    output->GetCellData()->AddArray(edgeLength);

    auto addCount = [&](const char* name, std::size_t value) {
      vtkNew<vtkIdTypeArray> a;
      a->SetName(name);
      a->InsertNextValue(static_cast<vtkIdType>(value));
      output->GetFieldData()->AddArray(a);
    };
    addCount("VertexCount", graph.vertexCount());
    addCount("EdgeCount", graph.edgeCount());
    addCount("ComponentCount", graph.componentCount());
    if (graph.componentCount() > 1)
    {
      vtkWarningMacro(<< "The graph has " << graph.componentCount()
                      << " connected components: no geodesic joins surfels of different components. One surface "
                         "also comes apart where its normals turn by more than MaxNormalAngle ("
                      << this->MaxNormalAngle << " degrees) between neighbours and "
                      << (this->JoinSharpCreases ? "the sharp-crease test sees no crease (knife edges over 170 degrees)"
                                                 : "JoinSharpCreases is off")
                      << "; raise MaxNormalAngle then.");
    }
    const std::string orientation = surfelkit::normalOrientationWarning(graph);
    if (!orientation.empty())
    {
      vtkWarningMacro(<< orientation);
    }
  }
  catch (const std::exception& error)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(error));
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSurfelGraph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NeighborCount: " << this->NeighborCount << "\n";
  os << indent << "UseSurfelRadius: " << this->UseSurfelRadius << "\n";
  os << indent << "UseNormals: " << this->UseNormals << "\n";
  os << indent << "MaxNormalAngle: " << this->MaxNormalAngle << "\n";
  os << indent << "MaxChordTilt: " << this->MaxChordTilt << "\n";
  os << indent << "JoinSharpCreases: " << this->JoinSharpCreases << "\n";
  os << indent << "PruneLongEdges: " << this->PruneLongEdges << "\n";
  os << indent << "IQRFactor: " << this->IQRFactor << "\n";
}
