// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelPLYReader.h"

#include "io/PlyIO.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfelPLYReader);

int vtkSurfelPLYReader::CanReadFile(const char* fileName)
{
  return fileName && surfelkit::canReadPly(fileName) ? 1 : 0;
}

void vtkSurfelPLYReader::ReadSurfels(const char* fileName, surfelkit::SurfelSet& out)
{
  out = surfelkit::readPly(fileName);
}
