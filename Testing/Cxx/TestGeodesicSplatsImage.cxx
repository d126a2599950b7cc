// SPDX-License-Identifier: BSD-3-Clause
// Image regression: the graph geodesic distance field on a surfel sphere, rendered as
// disks scaled by each surfel's Radius, with the shortest path as a red tube.
#include "vtkGraphGeodesics.h"
#include "vtkSurfelSphereSource.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>

int main(int argc, char* argv[])
{
  vtkNew<vtkSurfelSphereSource> sphere;
  sphere->SetSubdivisionLevel(5);
  vtkNew<vtkGraphGeodesics> geodesics;
  geodesics->SetInputConnection(sphere->GetOutputPort());
  geodesics->SetSourceId(0);
  geodesics->SetTargetId(2000);

  vtkNew<vtkLookupTable> colors;
  colors->SetHueRange(0.66, 0.0);
  colors->SetTableRange(0, 3.1416);
  colors->Build();

  // Opaque disks: the fragment shader keeps the unit circle of each splat.
  vtkNew<vtkPointGaussianMapper> splats;
  splats->SetInputConnection(geodesics->GetOutputPort(0));
  splats->SetScaleArray("Radius");
  splats->SetScaleFactor(1.0);
  splats->EmissiveOff();
  splats->SetSplatShaderCode("//VTK::Color::Impl\n"
                             "float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                             "if (dist2 > 1.0) { discard; }\n");
  splats->SetLookupTable(colors);
  splats->SetScalarModeToUsePointFieldData();
  splats->SelectColorArray("GeodesicDistance");
  splats->SetScalarRange(0, 3.1416);
  vtkNew<vtkActor> surfelActor;
  surfelActor->SetMapper(splats);

  vtkNew<vtkTubeFilter> tube;
  tube->SetInputConnection(geodesics->GetOutputPort(1));
  tube->SetRadius(0.015);
  tube->SetNumberOfSides(12);
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->SetInputConnection(tube->GetOutputPort());
  pathMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> pathActor;
  pathActor->SetMapper(pathMapper);
  pathActor->GetProperty()->SetColor(0.9, 0.1, 0.1);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(surfelActor);
  renderer->AddActor(pathActor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2.8, 1.8, 2.4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}
