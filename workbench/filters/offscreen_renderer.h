#pragma once
// Offscreen rendering of a mesh from a camera into an image: shaded surface,
// silhouette, or line drawing (silhouette + feature + boundary edges, hidden
// lines removed by the depth buffer). Retrieval renders its line-drawing views
// with it (thesis 3.3.2.2). Debian's VTK renders through GLX only, so an X
// display is required (PLATFORM.md, Headless rendering): without one the
// renderer throws sb::Error (NoDisplay) saying how to run under Xvfb.
#include <memory>

#include <opencv2/core.hpp>

#include "algorithms/core/camera.h"

class vtkPolyData;

namespace sb {

enum class RenderStyle {
  Surface,    // Phong-shaded grey surface on white
  Silhouette, // filled black silhouette on white
  Lines       // black silhouette, feature and boundary lines on white
};

struct RenderOptions {
  RenderStyle style = RenderStyle::Surface;
  double lineWidth = 1.5;         // pixels
  double featureAngleDeg = 60.0;  // dihedral angle above which an edge is a feature line
};

bool hasDisplay();
// Throws sb::Error (NoDisplay) with the hint "run under xvfb-run -a ..." when there is no X display.
void requireDisplay(const std::string& what);

// One offscreen render window, reused across renders (one GL context, one thread).
class OffscreenRenderer {
public:
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // 8-bit BGR image of camera.width x camera.height pixels.
  cv::Mat render(vtkPolyData* mesh, const Camera& camera, const RenderOptions& options = {});

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sb
