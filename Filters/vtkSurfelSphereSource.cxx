// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelSphereSource.h"

#include "surfaces/AnalyticSurfaces.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfelSphereSource);

void vtkSurfelSphereSource::Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out)
{
  out = surfelkit::makeSphere(this->SubdivisionLevel, this->Radius, perturbation);
}

void vtkSurfelSphereSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SubdivisionLevel: " << this->SubdivisionLevel << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
}
