#pragma once
// A template-modelling session (thesis 3.3, Figs. 34-37) as a repeatable
// input: the sketch, the camera it was drawn in, and for each sketched curve
// the guided occluding contour drawn on the template with the anchor pairs
// that tie them, plus the joint pairs for the skeleton step. JSON,
// "format": "sketchbench-session", versioned like the sketch and project.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/sketch.h"

namespace sb {

struct SessionCurve {
  int sketchStroke = 0;                         // index into sketch.strokes
  Polyline3 guidedContour;                      // on the template surface
  std::vector<std::pair<int, int>> anchors;     // (stroke point index, contour point index)
};

struct JointPair {
  std::string templateJoint; // a joint name of the template's skeleton
  std::string sketchJoint;   // a joint name of sketch.joints
};

// The silhouette warp of model from sketch (algorithms/deformation/silhouette_warp.h):
// pixel pairs in the session's camera, outline sample -> the sketch's border.
struct WarpPair {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
};
struct WarpField {
  int gridPx = 4;             // cell size of the displacement field
  double pairWeight = 10.0;   // the pairs' weight against the membrane's (per neighbouring cell)
  double depthExponent = 1.0; // depth scaled by the field's area ratio to this power (0: depth kept)
};
struct SessionWarp {
  std::vector<WarpPair> pairs; // empty: no warp
  WarpField field;
};

struct Session {
  std::string templateMesh; // path or "cgal:NAME" (optional; the CLI's --template wins)
  Camera camera;
  Sketch sketch;
  std::vector<SessionCurve> curves;
  std::vector<JointPair> jointPairs;
  // The skeleton step's thickening of each bone about its axis (factor of
  // the cross-section; model_from_sketch.h measures them on the sketch).
  std::map<std::string, double> boneScales;
  // The skeleton step's lengthening of each bone along its axis (a limb
  // drawn longer or shorter than the template's; alignBonesInView).
  std::map<std::string, double> boneLengths;
  // The skeleton step's fold relaxation (fold_relaxation.h's FoldRelaxParams):
  // rounds of rebuilding the skin the skinning turned over, and the rings of
  // vertices about those faces in the first round. Stored so that a replay
  // relaxes as the run that made the session did.
  int foldRelaxRounds = 3, foldRelaxRings = 2;
  // Applied after the skeleton step, before the curves (replays model from sketch).
  SessionWarp warp;
};

constexpr int kSessionFormatVersion = 1;

nlohmann::json toJson(const Session& session);
// Validates: stroke indices in range, contours of >= 2 finite points, anchors in range.
Session sessionFromJson(const nlohmann::json& j);
Session loadSession(const std::string& path);
void saveSession(const Session& session, const std::string& path); // atomic

// The parts shared with the project file. curvesFromJson validates against
// `sketch` (stroke indices, anchors) and names `what` in its errors; it throws
// sb::Error or nlohmann::json::exception for mistyped fields.
nlohmann::json curvesToJson(const std::vector<SessionCurve>& curves);
nlohmann::json jointPairsToJson(const std::vector<JointPair>& pairs);
std::vector<SessionCurve> curvesFromJson(const nlohmann::json& curves, const Sketch& sketch, const std::string& what);
std::vector<JointPair> jointPairsFromJson(const nlohmann::json& pairs);

// The stroke's points as a polyline in pixels.
Polyline2 strokePolyline(const Stroke& stroke);

} // namespace sb
