// SPDX-License-Identifier: BSD-3-Clause
// Image regression: the graph geodesic distance field on a surfel sphere, rendered as
// disks scaled by each surfel's Radius, with the shortest path as a red tube.
#include "vtkGraphGeodesics.h"
#include "vtkSurfelSphereSource.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>

int main(int argc, char* argv[])
{
  vtkNew<vtkSurfelSphereSource> sphere;
  sphere->SetSubdivisionLevel(5);
  vtkNew<vtkGraphGeodesics> geodesics;
  geodesics->SetInputConnection(sphere->GetOutputPort());
  geodesics->SetSourceId(0);
  geodesics->SetTargetId(400);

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

  // The path runs along chords, just under the disks: lift it by 1 % to keep it in sight.
  vtkNew<vtkTransform> lift;
  lift->Scale(1.01, 1.01, 1.01);
  vtkNew<vtkTransformPolyDataFilter> lifted;
  lifted->SetTransform(lift);
  lifted->SetInputConnection(geodesics->GetOutputPort(1));
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputConnection(lifted->GetOutputPort());
  tube->SetRadius(0.012);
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
  // Look at the middle of the path from outside, so that all of it faces the camera.
  geodesics->Update();
  double ps[3], pt[3], middle[3];
  geodesics->GetOutput(0)->GetPoint(0, ps);
  geodesics->GetOutput(0)->GetPoint(400, pt);
  for (int d = 0; d < 3; ++d)
  {
    middle[d] = ps[d] + pt[d];
  }
  vtkMath::Normalize(middle);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(4.5 * middle[0], 4.5 * middle[1], 4.5 * middle[2]);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}
