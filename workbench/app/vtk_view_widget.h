#pragma once
// VTK inside Qt 6: a QOpenGLWidget that owns a vtkGenericOpenGLRenderWindow.
// Debian's VTK Qt module is built against Qt 5 (PLATFORM.md, trap 1), so the
// project carries this small bridge instead of QVTKOpenGLNativeWidget.
#include <QOpenGLWidget>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;

namespace sb::app {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  vtkRenderer* renderer() const;

  // Picks the prop surface under a widget position; returns false when nothing is hit.
  bool pickSurface(const QPoint& pos, double world[3]);

signals:
  // A left click (press and release without dragging) on the surface.
  void surfaceClicked(double x, double y, double z);

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;

private:
  void setEventInformation(const QPoint& pos, Qt::KeyboardModifiers mods, int repeat = 0);
  void cleanupGL();
  static void onWindowEvent(vtkObject* caller, unsigned long event, void* client, void* callData);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  QMetaObject::Connection contextConnection_;
  QPoint pressPos_;
};

} // namespace sb::app
