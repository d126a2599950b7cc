// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelPWNReader.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "io/PwnIO.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkSurfelPWNReader);

vtkSurfelPWNReader::vtkSurfelPWNReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSurfelPWNReader::~vtkSurfelPWNReader()
{
  this->SetFileName(nullptr);
}

int vtkSurfelPWNReader::CanReadFile(const char* fileName)
{
  return fileName && surfelkit::canReadPwn(fileName) ? 1 : 0;
}

int vtkSurfelPWNReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName set.");
    return 0;
  }
  try
  {
    const surfelkit::SurfelSet surfels = surfelkit::readPwn(this->FileName);
    this->UpdateProgress(0.9);
    output->ShallowCopy(vtkSurfelKitConversion::ToPolyData(surfels));
  }
  catch (const std::exception& error)
  {
    // surfelkit::Error for bad files; std::bad_alloc for files too large for memory.
    vtkErrorMacro(<< error.what());
    return 0;
  }
  return 1;
}

void vtkSurfelPWNReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
