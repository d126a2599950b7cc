// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRetrievalScores.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "retrieval/Classification.h"
#include "retrieval/RetrievalScores.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRetrievalScores);

namespace
{
const char* const Who = "Retrieval Scores";

vtkNew<vtkDoubleArray> namedValue(const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  return a;
}
} // namespace

vtkRetrievalScores::vtkRetrievalScores()
{
  this->SetNumberOfOutputPorts(3);
  const surfelkit::RetrievalOptions defaults;
  this->RecallSteps = defaults.RecallSteps;
  this->MinOtherMembers = defaults.MinOtherMembers;
}

vtkRetrievalScores::~vtkRetrievalScores()
{
  this->SetClassificationFile(nullptr);
}

int vtkRetrievalScores::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkRetrievalScores::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0]);
  vtkTable* queries = vtkTable::GetData(outputVector, 0);
  vtkTable* curve = vtkTable::GetData(outputVector, 1);
  vtkImageData* image = vtkImageData::GetData(outputVector, 2);
  try
  {
    if (!this->ClassificationFile || !*this->ClassificationFile)
    {
      throw surfelkit::Error("no ClassificationFile (.cla) is set.");
    }
    const surfelkit::Classification cla = surfelkit::readCla(this->ClassificationFile);
    const vtkIdType n = input->GetNumberOfRows();
    vtkStringArray* nameColumn = vtkStringArray::SafeDownCast(input->GetColumnByName("Name"));
    std::vector<vtkDataArray*> columns;
    for (vtkIdType c = 0; c < input->GetNumberOfColumns(); ++c)
    {
      if (vtkDataArray* column = vtkDataArray::SafeDownCast(input->GetColumn(c)))
      {
        columns.push_back(column);
      }
    }
    if (n < 2 || static_cast<vtkIdType>(columns.size()) != n)
    {
      throw surfelkit::Error("the input must be an N x N distance matrix (N >= 2): it has " + std::to_string(n) +
        " rows and " + std::to_string(columns.size()) + " numeric columns.");
    }
    std::vector<std::string> names(n);
    std::vector<int> classOf(n, -1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (nameColumn)
      {
        names[i] = nameColumn->GetValue(i);
        classOf[i] = cla.classOf(names[i]);
      }
      else if (static_cast<std::size_t>(i) < cla.ModelNames.size())
      {
        names[i] = cla.ModelNames[i];
        classOf[i] = cla.ClassOfModel[i];
      }
    }
    // Unclassified models are allowed (a database may hold more than the benchmark
    // classifies), but the scores then cover fewer models than the matrix has: say so.
    std::size_t unclassified = 0;
    std::string examples;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (classOf[i] < 0 && unclassified++ < 3)
      {
        examples += (examples.empty() ? "" : ", ") + (names[i].empty() ? "row " + std::to_string(i) : names[i]);
      }
    }
    if (unclassified > 0)
    {
      vtkWarningMacro(<< unclassified << " of the " << n << " models are not in the classification file ("
                      << examples << (unclassified > 3 ? ", ..." : "")
                      << "): they are neither queries nor relevant to any query.");
    }
    std::vector<double> distances(std::size_t(n) * n);
    for (vtkIdType j = 0; j < n; ++j)
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        distances[std::size_t(i) * n + j] = columns[j]->GetComponent(i, 0);
      }
    }
    surfelkit::RetrievalOptions options;
    options.RecallSteps = this->RecallSteps;
    options.MinOtherMembers = this->MinOtherMembers;
    const surfelkit::RetrievalScores s = surfelkit::evaluateRetrieval(distances, classOf, options);

    vtkNew<vtkStringArray> queryName, className;
    queryName->SetName("Name");
    className->SetName("Class");
    const char* scoreNames[] = { "NearestNeighbor", "FirstTier", "SecondTier", "EMeasure", "DCG", "P50", "P100" };
    std::vector<vtkNew<vtkDoubleArray>> score(7);
    for (int k = 0; k < 7; ++k)
    {
      score[k]->SetName(scoreNames[k]);
    }
    for (const surfelkit::QueryScores& q : s.Queries)
    {
      queryName->InsertNextValue(names[q.Query]);
      className->InsertNextValue(cla.ClassNames[classOf[q.Query]]);
      const double values[] = { q.NearestNeighbor, q.FirstTier, q.SecondTier, q.EMeasure, q.DCG, q.P50, q.P100 };
      for (int k = 0; k < 7; ++k)
      {
        score[k]->InsertNextValue(values[k]);
      }
    }
    queries->AddColumn(queryName);
    queries->AddColumn(className);
    const double averages[] = { s.NearestNeighbor, s.FirstTier, s.SecondTier, s.EMeasure, s.DCG, s.P50, s.P100 };
    for (int k = 0; k < 7; ++k)
    {
      queries->AddColumn(score[k]);
      queries->GetFieldData()->AddArray(namedValue(scoreNames[k], averages[k]));
    }
    queries->GetFieldData()->AddArray(namedValue("QueryCount", double(s.Queries.size())));

    vtkNew<vtkDoubleArray> recall, precision;
    recall->SetName("Recall");
    precision->SetName("Precision");
    for (std::size_t l = 0; l < s.RecallLevels.size(); ++l)
    {
      recall->InsertNextValue(s.RecallLevels[l]);
      precision->InsertNextValue(s.Precision[l]);
    }
    curve->AddColumn(recall);
    curve->AddColumn(precision);

    const surfelkit::GreyImage grey = surfelkit::distanceMatrixImage(distances, classOf);
    image->SetExtent(0, grey.Width - 1, 0, grey.Height - 1, 0, 0);
    vtkNew<vtkUnsignedCharArray> pixels;
    pixels->SetName("Distance");
    pixels->SetNumberOfValues(vtkIdType(grey.Width) * grey.Height);
    for (int r = 0; r < grey.Height; ++r)
    {
      for (int c = 0; c < grey.Width; ++c)
      {
        pixels->SetValue(vtkIdType(r) * grey.Width + c, grey.Pixels[std::size_t(r) * grey.Width + c]);
      }
    }
    image->GetPointData()->SetScalars(pixels);
    vtkNew<vtkStringArray> order;
    order->SetName("Name");
    for (std::size_t k : grey.Order)
    {
      order->InsertNextValue(names[k]);
    }
    image->GetFieldData()->AddArray(order);
  }
  catch (const std::exception& error)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(Who, error));
    return 0;
  }
  return 1;
}

void vtkRetrievalScores::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClassificationFile: " << (this->ClassificationFile ? this->ClassificationFile : "(none)") << "\n";
  os << indent << "RecallSteps: " << this->RecallSteps << "\n";
  os << indent << "MinOtherMembers: " << this->MinOtherMembers << "\n";
}
