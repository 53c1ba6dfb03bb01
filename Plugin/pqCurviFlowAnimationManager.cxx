// SPDX-License-Identifier: BSD-3-Clause
#include "pqCurviFlowAnimationManager.h"

#include "pqApplicationCore.h"
#include "pqCurviFlowRepresentationName.h"
#include "pqRenderView.h"
#include "pqRepresentation.h"
#include "pqServerManagerModel.h"
#include "pqView.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <cstring>

namespace
{
using curviflow::ParaViewRepresentationName;
}

pqCurviFlowAnimationManager::pqCurviFlowAnimationManager(QObject* parent)
  : Superclass(parent)
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(
    model, &pqServerManagerModel::preViewAdded, this, &pqCurviFlowAnimationManager::onViewAdded);
  QObject::connect(model, &pqServerManagerModel::preViewRemoved, this,
    &pqCurviFlowAnimationManager::onViewRemoved);
  for (pqView* view : model->findItems<pqView*>())
  {
    this->onViewAdded(view); // (views made before the plugin was loaded)
  }
}

pqCurviFlowAnimationManager::~pqCurviFlowAnimationManager() = default;

bool pqCurviFlowAnimationManager::IsAnimating(pqView* view)
{
  for (pqRepresentation* rep : view->getRepresentations())
  {
    vtkSMProxy* proxy = rep ? rep->getProxy() : nullptr;
    if (!proxy || !proxy->GetProperty("Representation") || !proxy->GetProperty("StepsPerFrame"))
    {
      continue;
    }
    const char* kind = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
    if (kind && std::strcmp(kind, ParaViewRepresentationName) == 0 &&
      vtkSMPropertyHelper(proxy, "Visibility").GetAsInt() != 0 &&
      vtkSMPropertyHelper(proxy, "StepsPerFrame").GetAsInt() > 0)
    {
      return true;
    }
  }
  return false;
}

void pqCurviFlowAnimationManager::onViewAdded(pqView* view)
{
  if (qobject_cast<pqRenderView*>(view) && !this->Views.contains(view))
  {
    this->Views.insert(view);
    QObject::connect(view, &pqView::endRender, this, &pqCurviFlowAnimationManager::onRenderEnded);
  }
}

void pqCurviFlowAnimationManager::onViewRemoved(pqView* view)
{
  if (this->Views.remove(view))
  {
    QObject::disconnect(
      view, &pqView::endRender, this, &pqCurviFlowAnimationManager::onRenderEnded);
  }
}

void pqCurviFlowAnimationManager::onRenderEnded()
{
  auto* view = qobject_cast<pqView*>(this->sender());
  if (view && IsAnimating(view))
  {
    view->render(); // (deferred: the next frame after the event loop's pending work)
  }
}
