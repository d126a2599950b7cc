// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelOFFReader.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "io/OffIO.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkSurfelOFFReader);

vtkSurfelOFFReader::vtkSurfelOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSurfelOFFReader::~vtkSurfelOFFReader()
{
  this->SetFileName(nullptr);
}

int vtkSurfelOFFReader::CanReadFile(const char* fileName)
{
  return fileName && surfelkit::canReadOff(fileName) ? 1 : 0;
}

int vtkSurfelOFFReader::RequestData(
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
    const surfelkit::SurfelSet surfels = surfelkit::readOff(this->FileName);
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

void vtkSurfelOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
