// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqCurviFlowAnimationManager
 * @brief   the GUI's animation of "Curvilinear Texture Advection": renders while it is shown
 *
 * An auto-start component of the plugin (ParaView's GUI only). After a render view has
 * rendered, it asks that view for another render when one of its visible representations is
 * "Curvilinear Texture Advection" with StepsPerFrame > 0, so that the texture advances by
 * StepsPerFrame steps each frame for as long as it is shown (the representation's mapper
 * advances at every render; nothing else would ask for one). Renders are requested through
 * pqView::render(), which ParaView collapses and defers to its event loop, so the GUI stays
 * responsive. Hidden, with StepsPerFrame 0, or without such a representation, nothing runs.
 */
#ifndef pqCurviFlowAnimationManager_h
#define pqCurviFlowAnimationManager_h

#include <QObject>
#include <QSet>

class pqView;

class pqCurviFlowAnimationManager : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqCurviFlowAnimationManager(QObject* parent = nullptr);
  ~pqCurviFlowAnimationManager() override;

  /// The auto-start interface's calls (nothing to do: the constructor connects).
  void onStartup() {}
  void onShutdown() {}

  /// True when @p view shows a visible texture-advection representation that animates.
  static bool IsAnimating(pqView* view);

protected Q_SLOTS:
  void onViewAdded(pqView* view);
  void onViewRemoved(pqView* view);
  void onRenderEnded();

private:
  Q_DISABLE_COPY(pqCurviFlowAnimationManager)
  QSet<pqView*> Views;
};

#endif
