// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelCylinderSource.h"

#include "surfaces/AnalyticSurfaces.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfelCylinderSource);

void vtkSurfelCylinderSource::Generate(const surfelkit::SurfacePerturbation& perturbation, surfelkit::SurfelSet& out)
{
  out = surfelkit::makeCylinder(this->ResolutionAround, this->ResolutionAlong, this->Diameter, this->Height, perturbation);
}

void vtkSurfelCylinderSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ResolutionAround: " << this->ResolutionAround << "\n";
  os << indent << "ResolutionAlong: " << this->ResolutionAlong << "\n";
  os << indent << "Diameter: " << this->Diameter << "\n";
  os << indent << "Height: " << this->Height << "\n";
}
