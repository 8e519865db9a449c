#pragma once
// Synthetic template-modelling sessions: a repeatable stand-in for a person
// drawing (thesis 3.3, Figs. 34-37) where no recorded sessions exist. The
// guided contour is a stretch of the template's own occluding contour in the
// session camera; the sketch is its projection pushed sideways by a smooth
// bump (zero at both ends) with seeded pixel jitter, as a user redrawing a
// silhouette fuller or thinner; evenly spaced anchor pairs tie the curves.
#include <cstdint>

#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct SyntheticSessionParams {
  ViewSpec view{0, 0};
  int imageSize = 1024;           // the session camera's image, px
  double amplitudePx = 12.0;      // largest sideways push of the sketch, px
  double fraction = 0.35;         // share of the longest contour chain used as guided contour
  double centre = 0.5;            // where along that chain the used stretch is centred (0..1)
  double spacingPx = 3.0;         // sketch point spacing, px
  double jitterPx = 0.3;          // standard deviation of the hand jitter, px
  double contourDensity = 0.9;    // guided-contour points per sketch point (counts differ, as for a person)
  int anchors = 4;                // anchor pairs, evenly spaced along both curves (thesis: up to 10)
  std::uint64_t seed = 1;
};

// Throws sb::Error when the view shows no usable contour.
Session syntheticSession(const TriMesh& mesh, const SyntheticSessionParams& params);

} // namespace sb
