#pragma once
// sb::Camera <-> vtkCamera (the single place where the convention is mapped).
#include "algorithms/core/camera.h"

class vtkCamera;

namespace sb {
void applyCamera(const Camera& camera, vtkCamera* vtkCam);
Camera cameraFromVtk(vtkCamera* vtkCam, int width, int height);
} // namespace sb
