// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGDMDissimilarity.h"

#include "vtkGDMDescriptorBridge.h"
#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "retrieval/DescriptorDatabase.h"

#include <vtkAlgorithm.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <string>

vtkStandardNewMacro(vtkGDMDissimilarity);

namespace
{
const char* const Who = "GDM Dissimilarity";

// The descriptor of a port's data: a descriptor table as it is, a surfel set or mesh
// described with the given options (the filter reports warnings).
surfelkit::GdmDescriptor describe(
  vtkAlgorithm* filter, vtkDataObject* data, const surfelkit::GdmOptions& options, const char* port)
{
  if (!data)
  {
    throw surfelkit::Error(std::string("the ") + port + " input is missing.");
  }
  if (vtkTable* table = vtkTable::SafeDownCast(data))
  {
    return vtkGDMDescriptorBridge::FromTable(table);
  }
  surfelkit::GdmResult result = vtkGDMDescriptorBridge::Compute(data, options);
  if (!result.NormalOrientationWarning.empty())
  {
    vtkWarningWithObjectMacro(filter, << port << " input: " << result.NormalOrientationWarning);
  }
  return std::move(result.Descriptor);
}

void fillMatching(const surfelkit::GdmMatch& match, vtkTable* table)
{
  vtkNew<vtkIntArray> inputRow, sourceRow;
  inputRow->SetName("InputRow");
  sourceRow->SetName("SourceRow");
  vtkNew<vtkDoubleArray> cost;
  cost->SetName("Cost");
  for (std::size_t i = 0; i < match.SourceRowOf.size(); ++i)
  {
    inputRow->InsertNextValue(static_cast<int>(i));
    sourceRow->InsertNextValue(match.SourceRowOf[i]);
    cost->InsertNextValue(match.Costs[i]);
  }
  table->AddColumn(inputRow);
  table->AddColumn(sourceRow);
  table->AddColumn(cost);
}
} // namespace

vtkGDMDissimilarity::vtkGDMDissimilarity()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  const surfelkit::GdmOptions defaults;
  this->ReferenceCount = defaults.ReferenceCount;
  this->BinCount = defaults.BinCount;
  this->Seed = static_cast<int>(defaults.Seed);
}

vtkGDMDissimilarity::~vtkGDMDissimilarity()
{
  this->SetDatabaseDirectory(nullptr);
}

int vtkGDMDissimilarity::FillInputPortInformation(int, vtkInformation* info)
{
  // Surfel sets, meshes or descriptor tables; which ports are needed depends on the mode
  // (RequestData names a missing one).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkGDMDissimilarity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* source = vtkDataObject::GetData(inputVector[1]);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  vtkTable* matching = vtkTable::GetData(outputVector, 1);
  const surfelkit::HistogramDistance distance =
    this->HistogramDistance == SCALE_SEARCH ? surfelkit::HistogramDistance::ScaleSearch : surfelkit::HistogramDistance::ChiSquare;
  surfelkit::GdmOptions options;
  options.ReferenceCount = this->ReferenceCount;
  options.BinCount = this->BinCount;
  options.Seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  try
  {
    vtkSurfelKitConversion::RequireChoice(
      "HistogramDistance", this->HistogramDistance, { "Chi Square", "Scale Search" });
    vtkNew<vtkDoubleArray> dissimilarity;
    dissimilarity->SetName("Dissimilarity");
    if (!this->DatabaseDirectory || !*this->DatabaseDirectory)
    {
      const surfelkit::GdmDescriptor a = describe(this, input, options, "Input");
      this->UpdateProgress(0.45);
      const surfelkit::GdmDescriptor b = describe(this, source, options, "Source");
      this->UpdateProgress(0.9);
      const surfelkit::GdmMatch match = surfelkit::matchGdmDescriptors(a, b, distance);
      dissimilarity->InsertNextValue(match.Dissimilarity);
      output->AddColumn(dissimilarity);
      fillMatching(match, matching);
    }
    else
    {
      const surfelkit::DescriptorDatabase db = surfelkit::loadDescriptorDatabase(this->DatabaseDirectory);
      vtkNew<vtkStringArray> names;
      names->SetName("Name");
      if (this->AllPairs)
      {
        const std::vector<double> matrix = surfelkit::databaseDistanceMatrix(
          db, distance, [this](double f) { this->UpdateProgress(0.99 * f); });
        const std::size_t n = db.Names.size();
        for (const std::string& name : db.Names)
        {
          names->InsertNextValue(name);
        }
        output->AddColumn(names);
        for (std::size_t j = 0; j < n; ++j)
        {
          vtkNew<vtkDoubleArray> column;
          column->SetName(db.Names[j].c_str());
          column->SetNumberOfValues(static_cast<vtkIdType>(n));
          for (std::size_t i = 0; i < n; ++i)
          {
            column->SetValue(static_cast<vtkIdType>(i), matrix[i * n + j]);
          }
          output->AddColumn(column);
        }
      }
      else
      {
        // A surfel input is described as the database's models were.
        const surfelkit::GdmDescriptor& first = db.Descriptors.front();
        options.ReferenceCount = first.ReferenceCount;
        options.BinCount = first.BinCount;
        options.HistogramRange = first.HistogramRange;
        const surfelkit::GdmDescriptor query = describe(this, input, options, "Input");
        this->UpdateProgress(0.5);
        const std::vector<surfelkit::RankedModel> ranked = surfelkit::rankDatabase(query, db, distance);
        vtkNew<vtkIntArray> rank;
        rank->SetName("Rank");
        for (std::size_t k = 0; k < ranked.size(); ++k)
        {
          rank->InsertNextValue(static_cast<int>(k) + 1);
          names->InsertNextValue(db.Names[ranked[k].Index]);
          dissimilarity->InsertNextValue(ranked[k].Dissimilarity);
        }
        output->AddColumn(rank);
        output->AddColumn(names);
        output->AddColumn(dissimilarity);
        fillMatching(surfelkit::matchGdmDescriptors(query, db.Descriptors[ranked.front().Index], distance), matching);
      }
    }
    output->GetFieldData()->AddArray(dissimilarity);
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

void vtkGDMDissimilarity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HistogramDistance: " << (this->HistogramDistance == SCALE_SEARCH ? "ScaleSearch" : "ChiSquare") << "\n";
  os << indent << "ReferenceCount: " << this->ReferenceCount << "\n";
  os << indent << "BinCount: " << this->BinCount << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "DatabaseDirectory: " << (this->DatabaseDirectory ? this->DatabaseDirectory : "(none)") << "\n";
  os << indent << "AllPairs: " << this->AllPairs << "\n";
}
