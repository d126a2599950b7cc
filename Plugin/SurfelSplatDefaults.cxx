// SPDX-License-Identifier: BSD-3-Clause
// Surfels should appear as disks of their own size wherever ParaView shows them (GUI,
// pvpython, pvbatch). Server-manager XML can pick the representation type (Point
// Gaussian) but not its properties, so this part of the plugin watches representations
// being registered: when the producer's proxy carries the hint <SurfelSplats/> (for its
// port) and its output has a `Radius` point array, the Point Gaussian settings become
// disks scaled by that array.
// Users may change them afterwards as usual.
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkNew.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkPVXMLElement.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSourceProxy.h>

#include <cstring>

namespace
{
bool HasSplatHint(vtkSMProxy* producer, unsigned int port)
{
  vtkPVXMLElement* hints = producer ? producer->GetHints() : nullptr;
  if (!hints)
  {
    return false;
  }
  for (unsigned int i = 0; i < hints->GetNumberOfNestedElements(); ++i)
  {
    vtkPVXMLElement* hint = hints->GetNestedElement(i);
    int hintPort = 0;
    if (hint && hint->GetName() && std::strcmp(hint->GetName(), "SurfelSplats") == 0 &&
      (!hint->GetScalarAttribute("port", &hintPort) || hintPort == static_cast<int>(port)))
    {
      return true;
    }
  }
  return false;
}

void OnRegister(vtkObject*, unsigned long, void*, void* callData)
{
  const auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
  if (!info || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY || !info->GroupName ||
    std::strcmp(info->GroupName, "representations") != 0)
  {
    return;
  }
  vtkSMProxy* representation = info->Proxy;
  if (!representation || !representation->GetProperty("Input") || !representation->GetProperty("ScaleByArray") ||
    !representation->GetProperty("SetScaleArray"))
  {
    return;
  }
  vtkSMPropertyHelper input(representation, "Input");
  auto* producer = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy());
  const unsigned int port = input.GetOutputPort();
  // The pipeline is updated before it is shown, so the arrays are known here; a point
  // set without radii keeps ParaView's constant-size splats.
  if (!producer || !HasSplatHint(producer, port) ||
    !producer->GetDataInformation(port)->GetPointDataInformation()->GetArrayInformation("Radius"))
  {
    return;
  }
  vtkSMPropertyHelper(representation, "ScaleByArray").Set(1);
  vtkSMPropertyHelper(representation, "SetScaleArray").SetInputArrayToProcess(vtkDataObject::POINT, "Radius");
  vtkSMPropertyHelper(representation, "UseScaleFunction", /*quiet=*/true).Set(0);
  vtkSMPropertyHelper(representation, "GaussianRadius").Set(1.0);
  vtkSMPropertyHelper(representation, "ShaderPreset", /*quiet=*/true).Set("Plain circle");
  representation->UpdateVTKObjects();
}

// Installed when ParaView loads the plugin library.
struct SplatDefaultsInstaller
{
  SplatDefaultsInstaller()
  {
    if (vtkSMProxyManager* manager = vtkSMProxyManager::GetProxyManager())
    {
      vtkNew<vtkCallbackCommand> callback;
      callback->SetCallback(OnRegister);
      manager->AddObserver(vtkCommand::RegisterEvent, callback);
    }
  }
} installer;
} // namespace
