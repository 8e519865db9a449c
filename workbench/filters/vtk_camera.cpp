#include "workbench/filters/vtk_camera.h"

#include <vtkCamera.h>

namespace sb {

void applyCamera(const Camera& c, vtkCamera* cam) {
  cam->SetPosition(c.position.data());
  cam->SetFocalPoint(c.focalPoint.data());
  cam->SetViewUp(c.up.data());
  cam->SetParallelProjection(c.orthographic);
  cam->SetParallelScale(c.parallelScale);
  cam->SetViewAngle(c.viewAngleDeg);
  cam->OrthogonalizeViewUp();
}

Camera cameraFromVtk(vtkCamera* cam, int width, int height) {
  Camera c;
  cam->GetPosition(c.position.data());
  cam->GetFocalPoint(c.focalPoint.data());
  cam->GetViewUp(c.up.data());
  c.orthographic = cam->GetParallelProjection() != 0;
  c.parallelScale = cam->GetParallelScale();
  c.viewAngleDeg = cam->GetViewAngle();
  c.width = width;
  c.height = height;
  return c;
}

} // namespace sb
