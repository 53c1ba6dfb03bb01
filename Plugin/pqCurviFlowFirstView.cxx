// SPDX-License-Identifier: BSD-3-Clause
#include "pqCurviFlowFirstView.h"

#include "pqApplicationCore.h"
#include "pqCurviFlowRepresentationName.h"
#include "pqDataRepresentation.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"

#include "vtkDataObject.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMViewProxy.h"

#include <algorithm>
#include <cstring>

namespace
{
using curviflow::ParaViewRepresentationName;

bool IsTextureAdvection(vtkSMProxy* proxy)
{
  if (!proxy || !proxy->GetProperty("Representation"))
    return false;
  const char* kind = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
  return kind && std::strcmp(kind, ParaViewRepresentationName) == 0;
}
}

pqCurviFlowFirstView::pqCurviFlowFirstView(QObject* parent)
  : Superclass(parent)
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this,
    &pqCurviFlowFirstView::onRepresentationAdded);
  QObject::connect(model, &pqServerManagerModel::preRepresentationRemoved, this,
    [this](pqRepresentation* rep)
    {
      auto* data = qobject_cast<pqDataRepresentation*>(rep);
      vtkSMProxy* proxy = data ? data->getProxy() : nullptr;
      if (proxy && proxy->GetProperty("Representation"))
        this->Connections->Disconnect(proxy->GetProperty("Representation"));
      this->Framed.remove(data);
      this->Pending.remove(data);
    });
  for (pqRepresentation* rep : model->findItems<pqRepresentation*>())
  {
    this->onRepresentationAdded(rep); // (made before the plugin was loaded)
  }
}

pqCurviFlowFirstView::~pqCurviFlowFirstView() = default;

void pqCurviFlowFirstView::onRepresentationAdded(pqRepresentation* rep)
{
  auto* data = qobject_cast<pqDataRepresentation*>(rep);
  vtkSMProxy* proxy = data ? data->getProxy() : nullptr;
  if (!proxy || !proxy->GetProperty("Representation") || !proxy->GetProperty("BodyView"))
  {
    return;
  }
  if (IsTextureAdvection(proxy))
  {
    this->Framed.insert(data); // (shown so from the start, e.g. a loaded state: its camera)
  }
  this->Connections->Connect(proxy->GetProperty("Representation"), vtkCommand::ModifiedEvent, this,
    SLOT(onTypeChanged(vtkObject*, unsigned long, void*)), data);
}

void pqCurviFlowFirstView::onTypeChanged(vtkObject*, unsigned long, void* clientData)
{
  auto* rep = static_cast<pqDataRepresentation*>(clientData);
  if (!rep || this->Framed.contains(rep) || !IsTextureAdvection(rep->getProxy()) ||
    !qobject_cast<pqRenderView*>(rep->getView()))
  {
    return;
  }
  this->Framed.insert(rep);
  // The new type on the server, the grid delivered to the representation: its body view.
  vtkSMProxy* proxy = rep->getProxy();
  pqView* view = rep->getView();
  proxy->UpdateVTKObjects();
  view->getViewProxy()->Update(); // (the data delivered; the texture is made at the render)
  ColorBySpeed(rep);
  if (!FrameBody(rep))
  {
    this->Pending.insert(rep);
    QObject::connect(
      view, &pqView::endRender, this, &pqCurviFlowFirstView::onRenderEnded, Qt::UniqueConnection);
  }
}

void pqCurviFlowFirstView::onRenderEnded()
{
  auto* view = qobject_cast<pqView*>(this->sender());
  for (pqDataRepresentation* rep : this->Pending.values())
  {
    if (rep->getView() == view)
    {
      this->Pending.remove(rep);
      FrameBody(rep);
    }
  }
}

bool pqCurviFlowFirstView::ColorBySpeed(pqDataRepresentation* rep)
{
  vtkSMProxy* proxy = rep->getProxy();
  if (vtkSMPVRepresentationProxy::GetUsingScalarColoring(proxy))
    return false;
  proxy->UpdatePropertyInformation(proxy->GetProperty("AdvectedVectors"));
  const char* vectors = vtkSMPropertyHelper(proxy, "AdvectedVectors").GetAsString();
  if (!vectors || !*vectors)
    return false;
  // (A vector array colours by its magnitude.)
  return vtkSMPVRepresentationProxy::SetScalarColoring(proxy, vectors, vtkDataObject::POINT);
}

bool pqCurviFlowFirstView::FrameBody(pqDataRepresentation* rep)
{
  vtkSMProxy* proxy = rep->getProxy();
  pqView* view = rep->getView();
  if (!view)
    return false;
  proxy->UpdatePropertyInformation(proxy->GetProperty("BodyView"));
  double camera[10];
  vtkSMPropertyHelper(proxy, "BodyView").Get(camera, 10);
  if (std::all_of(camera, camera + 10, [](double v) { return v == 0.0; }))
    return false;
  vtkSMProxy* viewProxy = view->getProxy();
  vtkSMPropertyHelper(viewProxy, "CameraPosition").Set(camera, 3);
  vtkSMPropertyHelper(viewProxy, "CameraFocalPoint").Set(camera + 3, 3);
  vtkSMPropertyHelper(viewProxy, "CameraViewUp").Set(camera + 6, 3);
  vtkSMPropertyHelper(viewProxy, "CameraViewAngle").Set(camera[9]);
  viewProxy->UpdateVTKObjects();
  view->render();
  return true;
}
