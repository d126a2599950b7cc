// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelOFFReader.h"

#include "io/OffIO.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfelOFFReader);

int vtkSurfelOFFReader::CanReadFile(const char* fileName)
{
  return fileName && surfelkit::canReadOff(fileName) ? 1 : 0;
}

void vtkSurfelOFFReader::ReadSurfels(const char* fileName, surfelkit::SurfelSet& out)
{
  out = surfelkit::readOff(fileName);
}
