#pragma once
// Baseline correspondence without anchors: the hidden-Markov-model matching
// of Kraevoy, Sheffer & van de Panne 2009 ("Modeling from contour drawings"),
// as ALGORITHMS.md (chapter 3, item 8) summarises it. Observations are the
// sketch points with their 2D normals; the hidden states are the template's
// contour-band vertices (|n.v| below the band threshold, eq 3.6), all of
// them, for every observation; the emission favours small 2D distance and
// agreeing normals; the transition between consecutive states compares their
// 3D distance along the mesh (edge paths), seen at the image's scale, with
// the 2D step between consecutive sketch points, and only states that close
// along the mesh follow one another (a match never jumps between parts that
// merely overlap in the image). Viterbi gives the most likely vertex
// sequence. The published method alternates this matching with a
// deformation towards the sketch (kraevoyMatchAndDeform in
// template_deformation.h).
#include <vector>

#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/correspondence/contour_correspondence.h"

namespace sb {

struct HmmCorrespondenceParams {
  double bandThreshold = 0.3;  // states: vertices with |n.v| below this (eq 3.6)
  double sigmaDistancePx = 8;  // emission: 2D distance scale
  double sigmaNormal = 0.5;    // emission: (1 - cos) scale of the normal agreement
  double sigmaStepPx = 6;      // transition: scale of |3D step along the mesh, in px - 2D step|
  // Transitions: states within this many times the longest 2D step (in world
  // units at the image's scale) along the mesh, and at least this many times
  // the mean edge length, may follow one another.
  double maxStepFactor = 3.0;
};

// What the matching used, for tests and the report.
struct HmmMatch {
  std::vector<int> band;  // the states: every band vertex
  std::vector<int> path;  // the state of each sketch point (a band vertex)
  double transitionRadius = 0; // world units along the mesh
};

// Handles (targets: the sketch points unprojected at each vertex's depth).
// Throws sb::Error for sketches of fewer than 2 points, no band vertices, or
// a sketch that no chain of band vertices can follow.
Handles hmmCorrespondence(const TriMesh& mesh, const Camera& camera, const Polyline2& sketch,
                          const HmmCorrespondenceParams& params = {}, HmmMatch* match = nullptr);

} // namespace sb
