// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqCurviFlowFirstView
 * @brief   the GUI's first picture of "Curvilinear Texture Advection": a camera that sees the
 *          body
 *
 * An auto-start component of the plugin (ParaView's GUI only). ParaView resets the camera to
 * the data's bounds from +z; a thin body (a wing, a fin) is then often seen edge-on. The first
 * time a data representation is switched to "Curvilinear Texture Advection", this component
 * moves its view's camera to the representation's BodyView (curviflow-render's default view:
 * across the mean flow, from the side where the no-slip walls are largest on the screen) and
 * renders; a representation in a solid colour is coloured by its advected vectors' magnitude
 * (curviflow-render's colouring). It asks for the view's update first, so that the texture is sized
 * and advected once, for that camera; where the body view is known only after a render, it moves
 * the camera after that render. Later switches, and representations without walls, leave the
 * camera alone.
 */
#ifndef pqCurviFlowFirstView_h
#define pqCurviFlowFirstView_h

#include <QObject>
#include <QPointer>
#include <QSet>

#include "vtkNew.h"

class pqDataRepresentation;
class pqRepresentation;
class vtkEventQtSlotConnect;
class vtkObject;

class pqCurviFlowFirstView : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqCurviFlowFirstView(QObject* parent = nullptr);
  ~pqCurviFlowFirstView() override;

  /// The auto-start interface's calls (nothing to do: the constructor connects).
  void onStartup() {}
  void onShutdown() {}

  /// Moves @p rep's view's camera to its BodyView and renders; false (nothing moved) when the
  /// representation knows no body view yet.
  static bool FrameBody(pqDataRepresentation* rep);

  /// Colours @p rep by its advected vectors' magnitude (as curviflow-render does) unless it is
  /// coloured by an array already; false when it leaves the colouring alone.
  static bool ColorBySpeed(pqDataRepresentation* rep);

protected Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* rep);
  void onTypeChanged(vtkObject* caller, unsigned long event, void* clientData);
  void onRenderEnded();

private:
  Q_DISABLE_COPY(pqCurviFlowFirstView)
  vtkNew<vtkEventQtSlotConnect> Connections;
  QSet<pqDataRepresentation*> Framed;  ///< switched once already: left alone
  QSet<pqDataRepresentation*> Pending; ///< framed after their view's next render
};

#endif
