// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelPWNReader.h"

#include "io/PwnIO.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfelPWNReader);

int vtkSurfelPWNReader::CanReadFile(const char* fileName)
{
  return fileName && surfelkit::canReadPwn(fileName) ? 1 : 0;
}

void vtkSurfelPWNReader::ReadSurfels(const char* fileName, surfelkit::SurfelSet& out)
{
  out = surfelkit::readPwn(fileName);
}
