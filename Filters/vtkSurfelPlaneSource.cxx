// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelPlaneSource.h"

#include "surfaces/AnalyticSurfaces.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfelPlaneSource);

void vtkSurfelPlaneSource::Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out)
{
  out = surfelkit::makePlane(this->Resolution[0], this->Resolution[1], this->Size, perturbation);
}

void vtkSurfelPlaneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << "\n";
  os << indent << "Size: " << this->Size << "\n";
}
