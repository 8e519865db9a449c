#include "workbench/filters/offscreen_renderer.h"

#include <cstdlib>

#include <opencv2/imgproc.hpp>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFeatureEdges.h>
#include <vtkImageData.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataSilhouette.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include "algorithms/core/error.h"
#include "workbench/filters/vtk_camera.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

bool hasDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

void requireDisplay(const std::string& what) {
  if (!hasDisplay())
    throw Error(ErrorCode::NoDisplay, what + " needs an X display (Debian's VTK renders through GLX only); run it as "
                                             "'xvfb-run -a -s \"-screen 0 1920x1080x24\" <command>'");
}

struct OffscreenRenderer::Impl {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
};

OffscreenRenderer::OffscreenRenderer() {
  requireDisplay("offscreen rendering");
  impl_ = std::make_unique<Impl>();
  impl_->window->SetOffScreenRendering(1);
  impl_->window->SetMultiSamples(0);
  impl_->window->AddRenderer(impl_->renderer);
  impl_->renderer->SetBackground(1, 1, 1);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_) impl_->window->Finalize();
}

cv::Mat OffscreenRenderer::render(vtkPolyData* mesh, const Camera& camera, const RenderOptions& options) {
  if (!mesh || mesh->GetNumberOfPoints() == 0) throw Error(ErrorCode::InvalidMesh, "cannot render an empty mesh");
  if (camera.width <= 0 || camera.height <= 0 || camera.width > 8192 || camera.height > 8192)
    throw Error(ErrorCode::InvalidArgument, "render size must be in 1..8192 pixels");
  vtkRenderer* ren = impl_->renderer;
  ren->RemoveAllViewProps();
  impl_->window->SetSize(camera.width, camera.height);
  applyCamera(camera, ren->GetActiveCamera());

  // Surface (shaded grey, or white as a depth mask for the line styles).
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(normals->GetOutputPort());
  surfaceMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surface;
  surface->SetMapper(surfaceMapper);
  switch (options.style) {
  case RenderStyle::Surface:
    surface->GetProperty()->SetColor(0.78, 0.78, 0.8);
    surface->GetProperty()->SetSpecular(0.2);
    break;
  case RenderStyle::Silhouette:
    surface->GetProperty()->SetColor(0, 0, 0);
    surface->GetProperty()->LightingOff();
    break;
  case RenderStyle::Lines:
    surface->GetProperty()->SetColor(1, 1, 1);
    surface->GetProperty()->LightingOff();
    break;
  }
  ren->AddActor(surface);

  if (options.style == RenderStyle::Lines) {
    // Lines drawn over the white depth mask; polygon offset pushes the surface
    // back so visible lines win the depth test and hidden ones lose it.
    vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
    vtkNew<vtkPolyDataSilhouette> silhouette;
    silhouette->SetInputData(mesh);
    silhouette->SetCamera(ren->GetActiveCamera());
    silhouette->BorderEdgesOn();
    silhouette->SetEnableFeatureAngle(0);
    vtkNew<vtkFeatureEdges> features;
    features->SetInputData(mesh);
    features->BoundaryEdgesOn();
    features->FeatureEdgesOn();
    features->SetFeatureAngle(options.featureAngleDeg);
    features->NonManifoldEdgesOff();
    features->ManifoldEdgesOff();
    features->ColoringOff();
    for (vtkAlgorithm* src : {static_cast<vtkAlgorithm*>(silhouette), static_cast<vtkAlgorithm*>(features)}) {
      vtkNew<vtkPolyDataMapper> m;
      m->SetInputConnection(src->GetOutputPort());
      m->ScalarVisibilityOff();
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      a->GetProperty()->SetColor(0, 0, 0);
      a->GetProperty()->SetLineWidth(static_cast<float>(options.lineWidth));
      a->GetProperty()->LightingOff();
      ren->AddActor(a);
    }
  }
  ren->ResetCameraClippingRange();
  impl_->window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  cv::Mat rgb = toMat(grab->GetOutput());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  ren->RemoveAllViewProps();
  return bgr;
}

} // namespace sb
