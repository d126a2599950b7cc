// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelPLYWriter.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "io/PlyIO.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <exception>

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
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkSurfelPLYWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileType: " << (this->FileType == VTK_ASCII ? "ASCII" : "Binary") << "\n";
}
