// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelFileReader.h"

#include "vtkSurfelKitConversion.h"

#include "common/SurfelSet.h"

#include <vtkInformationVector.h>
#include <vtkPolyData.h>

#include <exception>

vtkSurfelFileReader::vtkSurfelFileReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSurfelFileReader::~vtkSurfelFileReader()
{
  this->SetFileName(nullptr);
}

int vtkSurfelFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->FileName || !*this->FileName)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< "No FileName set.");
    return 0;
  }
  try
  {
    surfelkit::SurfelSet surfels;
    this->ReadSurfels(this->FileName, surfels);
    this->UpdateProgress(0.9);
    output->ShallowCopy(vtkSurfelKitConversion::ToPolyData(surfels));
  }
  catch (const std::exception& error)
  {
    // surfelkit::Error for bad files; std::bad_alloc for files too large for memory.
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(error));
    return 0;
  }
  return 1;
}

void vtkSurfelFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
