// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGDMDescriptorBridge.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "common/Validate.h"
#include "surfelize/Surfelizer.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkTable.h>

#include <algorithm>
#include <string>

namespace
{
const char* const Who = "Geodesic Distance Matrix";

std::string binName(int k)
{
  return "Bin" + std::to_string(k);
}

double fieldValue(vtkTable* table, const char* name)
{
  vtkDataArray* array = table->GetFieldData() ? table->GetFieldData()->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() < 1)
  {
    throw surfelkit::Error(std::string("the descriptor table has no field array '") + name +
      "' (expected the output of Geodesic Distance Matrix).");
  }
  return array->GetComponent(0, 0);
}
} // namespace

surfelkit::GdmResult vtkGDMDescriptorBridge::Compute(
  vtkDataObject* data, const surfelkit::GdmOptions& options, const std::function<void(double)>& progress)
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(data);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    throw surfelkit::Error(std::string(Who) + ": the input has no points.");
  }
  vtkPointData* pd = input->GetPointData();
  if (pd->GetArray("SamplingOrder") && pd->GetArray("SurfelId") && !pd->GetArray("Normals"))
  {
    throw surfelkit::Error(std::string(Who) + ": the input is the reference points of a Geodesic Distance Matrix " +
      "(its output port 0); connect its descriptor (output port 1) instead, or the surfels themselves.");
  }
  vtkSurfelKitConversion::BorrowedSurfels surfels;
  vtkSurfelKitConversion::Borrow(input, surfels);
  surfelkit::SurfelSet mesh, surfelized;
  const bool isMesh = (!surfels.View.normals || !surfels.View.radii) &&
    input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0;
  if (isMesh)
  {
    // A mesh is surfelized on the fly with Surfelize Mesh's defaults (thesis 4.3), so a
    // mesh and the surfel set made from it describe alike.
    vtkSurfelKitConversion::ToSurfelSet(input, mesh);
    surfelized = surfelkit::surfelize(surfelkit::meshView(mesh)).surfels;
    surfels.View = surfelized.view();
  }
  surfelkit::requirePoints(surfels.View, Who);
  surfelkit::requireNormals(surfels.View, Who, "run 'Estimate Surfels' first or give a triangle mesh");
  surfelkit::requireRadii(surfels.View, Who, "run 'Estimate Surfels' first or give a triangle mesh");
  surfelkit::GdmResult result = surfelkit::computeGeodesicDistanceMatrix(surfels.View, options, progress);
  if (isMesh)
  {
    result.ReferenceIds.assign(result.ReferenceIds.size(), NoInputId); // surfels, not input points
  }
  return result;
}

void vtkGDMDescriptorBridge::ToTable(const surfelkit::GdmDescriptor& d, vtkTable* table)
{
  table->Initialize();
  for (int k = 0; k < d.BinCount; ++k)
  {
    vtkNew<vtkFloatArray> column;
    column->SetName(binName(k).c_str());
    column->SetNumberOfValues(d.ReferenceCount);
    for (int i = 0; i < d.ReferenceCount; ++i)
    {
      column->SetValue(i, d.row(i)[k]);
    }
    table->AddColumn(column);
  }
  vtkNew<vtkIntArray> m, b;
  m->SetName("ReferenceCount");
  m->InsertNextValue(d.ReferenceCount);
  b->SetName("BinCount");
  b->InsertNextValue(d.BinCount);
  vtkNew<vtkDoubleArray> range;
  range->SetName("HistogramRange");
  range->InsertNextValue(d.HistogramRange);
  table->GetFieldData()->AddArray(m);
  table->GetFieldData()->AddArray(b);
  table->GetFieldData()->AddArray(range);
}

surfelkit::GdmDescriptor vtkGDMDescriptorBridge::FromTable(vtkTable* table)
{
  surfelkit::GdmDescriptor d;
  d.ReferenceCount = static_cast<int>(fieldValue(table, "ReferenceCount"));
  d.BinCount = static_cast<int>(fieldValue(table, "BinCount"));
  d.HistogramRange = fieldValue(table, "HistogramRange");
  if (table->GetNumberOfRows() != d.ReferenceCount)
  {
    throw surfelkit::Error("the descriptor table has " + std::to_string(table->GetNumberOfRows()) +
      " rows, its ReferenceCount says " + std::to_string(d.ReferenceCount) + ".");
  }
  d.Histograms.assign(std::size_t(d.ReferenceCount) * std::max(d.BinCount, 0), 0.f);
  for (int k = 0; k < d.BinCount; ++k)
  {
    vtkDataArray* column = vtkArrayDownCast<vtkDataArray>(table->GetColumnByName(binName(k).c_str()));
    if (!column)
    {
      throw surfelkit::Error("the descriptor table has no numeric column '" + binName(k) + "'.");
    }
    for (int i = 0; i < d.ReferenceCount; ++i)
    {
      d.Histograms[std::size_t(i) * d.BinCount + k] = static_cast<float>(column->GetComponent(i, 0));
    }
  }
  surfelkit::requireValidDescriptor(d, "the descriptor table");
  return d;
}

