#pragma once
// Baseline correspondence without anchors: the hidden-Markov-model matching
// of Kraevoy, Sheffer & van de Panne 2009 ("Modeling from contour drawings"),
// as summarised in ALGORITHMS.md (chapter 3, item 8). Observations are the
// sketch points with their 2D normals; hidden states are candidate contour
// vertices of the template (the |n.v| band of eq 3.6), restricted per
// observation to the nearest candidates in the image; the emission favours
// small 2D distance and agreeing normals; the transition favours 3D steps
// whose projected length matches the 2D step between consecutive sketch
// points. Viterbi gives the most likely vertex sequence.
#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/correspondence/contour_correspondence.h"

namespace sb {

struct HmmCorrespondenceParams {
  double bandThreshold = 0.3;  // candidates: vertices with |n.v| below this (eq 3.6)
  int candidatesPerPoint = 24; // nearest band vertices in the image per sketch point
  double sigmaDistancePx = 8;  // emission: 2D distance scale
  double sigmaNormal = 0.5;    // emission: (1 - cos) scale of the normal agreement
  double sigmaStepPx = 6;      // transition: scale of |projected 3D step - 2D step|
};

// Handles (targets: the sketch points unprojected at each vertex's depth).
// Throws sb::Error for sketches of fewer than 2 points or no candidates.
Handles hmmCorrespondence(const TriMesh& mesh, const Camera& camera, const Polyline2& sketch,
                          const HmmCorrespondenceParams& params = {});

} // namespace sb
