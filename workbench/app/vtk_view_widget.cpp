#include "workbench/app/vtk_view_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace sb::app {

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetMultiSamples(0); // PLATFORM.md: no multisampling with Qt's FBO
  window_->SetFrameBlitModeToBlitToCurrent(); // into Qt's framebuffer bound for paintGL
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.93, 0.94, 0.96);
  renderer_->SetBackground2(0.75, 0.78, 0.84);
  renderer_->GradientBackgroundOn();
  window_->AddRenderer(renderer_);
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  interactor_->EnableRenderOff(); // we render in paintGL, on Qt's schedule
  interactor_->Initialize();

  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(this);
  cb->SetCallback(&VtkViewWidget::onWindowEvent);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, cb);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, cb);
  window_->AddObserver(vtkCommand::WindowFrameEvent, cb);
  window_->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, cb);
  window_->AddObserver(vtkCommand::WindowIsDirectEvent, cb);
  interactor_->AddObserver(vtkCommand::RenderEvent, cb);

  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 200);
}

vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return window_; }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return interactor_; }
vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }

VtkViewWidget::~VtkViewWidget() {
  // The handler must not fire after the VTK members are gone (PLATFORM.md).
  QObject::disconnect(contextConnection_);
  makeCurrent();
  cleanupGL();
  doneCurrent();
}

void VtkViewWidget::onWindowEvent(vtkObject*, unsigned long event, void* client, void* callData) {
  auto* self = static_cast<VtkViewWidget*>(client);
  switch (event) {
  case vtkCommand::WindowMakeCurrentEvent:
    // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer mid-render.
    if (self->context()) self->context()->makeCurrent(self->context()->surface());
    break;
  case vtkCommand::WindowIsCurrentEvent:
    *static_cast<bool*>(callData) = self->context() && QOpenGLContext::currentContext() == self->context();
    break;
  case vtkCommand::WindowSupportsOpenGLEvent:
  case vtkCommand::WindowIsDirectEvent:
    *static_cast<int*>(callData) = 1;
    break;
  case vtkCommand::RenderEvent: self->update(); break;
  default: break; // WindowFrameEvent: Qt swaps the buffers itself
  }
}

void VtkViewWidget::initializeGL() {
  window_->SetOwnContext(false);
  window_->OpenGLInitContext();
  contextConnection_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { cleanupGL(); });
}

void VtkViewWidget::cleanupGL() {
  if (window_) window_->ReleaseGraphicsResources(window_);
}

void VtkViewWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr), ph = static_cast<int>(h * dpr);
  window_->SetSize(pw, ph);
  interactor_->UpdateSize(pw, ph);
}

void VtkViewWidget::paintGL() {
  window_->SetReadyForRendering(true);
  window_->Render();
  // Mesa leaves alpha at 0 and Qt would composite the widget black (PLATFORM.md).
  QOpenGLFunctions* gl = context()->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  window_->SetReadyForRendering(false);
}

void VtkViewWidget::setEventInformation(const QPoint& pos, Qt::KeyboardModifiers mods, int repeat) {
  const qreal dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr), static_cast<int>(pos.y() * dpr),
                                        (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0,
                                        repeat);
  interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* e) {
  pressPos_ = e->position().toPoint();
  setEventInformation(pressPos_, e->modifiers(), e->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  switch (e->button()) {
  case Qt::LeftButton: interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
  case Qt::MiddleButton: interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
  case Qt::RightButton: interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent); break;
  default: break;
  }
  update();
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* e) {
  setEventInformation(e->position().toPoint(), e->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
  update();
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  setEventInformation(pos, e->modifiers());
  switch (e->button()) {
  case Qt::LeftButton: interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
  case Qt::MiddleButton: interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
  case Qt::RightButton: interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
  default: break;
  }
  if (e->button() == Qt::LeftButton && (pos - pressPos_).manhattanLength() <= 3) {
    double w[3];
    if (pickSurface(pos, w)) emit surfaceClicked(w[0], w[1], w[2]);
  }
  update();
}

void VtkViewWidget::wheelEvent(QWheelEvent* e) {
  setEventInformation(e->position().toPoint(), e->modifiers());
  interactor_->InvokeEvent(e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                   : vtkCommand::MouseWheelBackwardEvent);
  update();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* e) {
  const QByteArray text = e->text().toLatin1();
  interactor_->SetKeyCode(text.isEmpty() ? 0 : text[0]);
  interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
  interactor_->InvokeEvent(vtkCommand::CharEvent);
  update();
}

void VtkViewWidget::keyReleaseEvent(QKeyEvent* e) {
  const QByteArray text = e->text().toLatin1();
  interactor_->SetKeyCode(text.isEmpty() ? 0 : text[0]);
  interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent);
}

bool VtkViewWidget::pickSurface(const QPoint& pos, double world[3]) {
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  const qreal dpr = devicePixelRatioF();
  const int x = static_cast<int>(pos.x() * dpr), y = static_cast<int>((height() - 1 - pos.y()) * dpr);
  if (!picker->Pick(x, y, 0, renderer_)) return false;
  picker->GetPickPosition(world);
  return picker->GetCellId() >= 0;
}

} // namespace sb::app
