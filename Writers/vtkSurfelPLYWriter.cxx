// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelPLYWriter.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "io/PlyIO.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <exception>
#include <utility>

vtkStandardNewMacro(vtkSurfelPLYWriter);

vtkSurfelPLYWriter::vtkSurfelPLYWriter() = default;

vtkSurfelPLYWriter::~vtkSurfelPLYWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkSurfelPLYWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

vtkPolyData* vtkSurfelPLYWriter::GetInput(int port)
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput(port));
}

int vtkSurfelPLYWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkSurfelPLYWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "The input has no points: nothing to write to " << this->FileName);
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  if (this->FileType != VTK_ASCII && this->FileType != VTK_BINARY)
  {
    vtkErrorMacro(<< "FileType must be " << VTK_ASCII << " (ASCII) or " << VTK_BINARY << " (binary), got "
                  << this->FileType << ": nothing written to " << this->FileName);
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  // The conversion leaves an array of another shape out, and the file would go without
  // it unsaid (the filters refuse such input too).
  vtkPointData* pd = input->GetPointData();
  using Expected = std::pair<vtkDataArray*, int>; // an array the conversion reads, its components
  for (const Expected& expected : { Expected{ pd->GetArray("Normals"), 3 }, Expected{ pd->GetNormals(), 3 },
         Expected{ pd->GetArray("Radius"), 1 } })
  {
    const auto [array, components] = expected;
    if (array && array->GetNumberOfComponents() != components)
    {
      vtkErrorMacro(<< "The '" << (array->GetName() ? array->GetName() : "normals") << "' array has "
                    << array->GetNumberOfComponents() << " components, not " << components
                    << ": nothing written to " << this->FileName);
      this->SetErrorCode(vtkErrorCode::UserError);
      return;
    }
  }
  try
  {
    surfelkit::SurfelSet surfels;
    vtkSurfelKitConversion::ToSurfelSet(input, surfels);
    surfelkit::writePly(this->FileName, surfels,
      this->FileType == VTK_ASCII ? surfelkit::PlyFormat::Ascii
                                  : surfelkit::PlyFormat::BinaryLittleEndian);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(error));
    const bool diskFull = dynamic_cast<const surfelkit::DiskFullError*>(&error) != nullptr;
    const bool fileFailed = dynamic_cast<const surfelkit::FileError*>(&error) != nullptr;
    this->SetErrorCode(diskFull ? vtkErrorCode::OutOfDiskSpaceError
        : fileFailed            ? vtkErrorCode::CannotOpenFileError
                                : vtkErrorCode::UserError);
  }
}

void vtkSurfelPLYWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileType: " << (this->FileType == VTK_ASCII ? "ASCII" : "Binary") << "\n";
}
