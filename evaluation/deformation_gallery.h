#pragma once
// Pictures of template deformations, so that a reader sees each result and
// not only its numbers: the template
// with the sketch drawn over it and every method's result, each rendered from
// the session's view, close up on the edited region, and from the side.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

class OffscreenRenderer;

struct GalleryColumn {
  std::string label; // e.g. "template", "MVC"
  TriMesh mesh;
};

// The cameras of the three rows: the session's view, a close-up centred on
// the sketch (its extent plus a margin), and the view turned 90 degrees about
// the session camera's up axis. Each has tile x tile pixels.
std::vector<Camera> galleryCameras(const Session& session, int tile);

// One BGR image: a row per camera of galleryCameras, a column per entry; the
// session's sketch strokes (red) are drawn over the first column in the first
// two rows. With `wholeSketch` (model from sketch, whose session keeps only the
// matched pieces), every stroke the user drew is drawn over every column in
// those rows instead, so each stage is seen against the whole drawing. Needs an
// X display (OffscreenRenderer). Throws sb::Error for an empty column list.
cv::Mat deformationGallery(const std::vector<GalleryColumn>& columns, const Session& session, int tile,
                           OffscreenRenderer& renderer, const Sketch* wholeSketch = nullptr);

} // namespace sb
