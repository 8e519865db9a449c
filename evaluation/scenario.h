#pragma once
// Scenarios: a shipped script of a user's actions (the strokes drawn, the
// commands chosen, their parameters) replayed through the same algorithms the
// workbench's commands run, so that a newcomer gets a whole character from
// one command and sees how it was built (`sketchbench scenario run NAME`).
// The file (JSON, "format": "sketchbench-scenario", version 1):
//   {"name", "title", "system", "thesis_figures", "steps": [STEP, ...]}
// Steps of the Sketch-to-Box system (thesis chapter 5), parts named by the
// box step that drew them:
//   {"action": "box", "part": NAME, "view": "front|side|top", "strokes": [[[x, y], ...], ...]}
//       Boxes > Draw box as strokes, the strokes, Finish box: the box read from
//       its edges (box_strokes.h), joined to the part it touches (5.3.1.8).
//   {"action": "muscle", "parts": [NAME, ...]}
//       select the parts, Boxes > Retrieve muscle: each part's best muscle
//       of the database fitted in by cage deformation (5.3.2.1).
//   {"action": "sculpt", "op": "cut|bend|extrude|stretch", "part": NAME, "view": V, "stroke": [[x, y], ...]}
//       Boxes > Sculpt tool and its stroke (5.3.2.2).
//   {"action": "pose", "view": V, "stroke": [[x, y], ...]}
//       a stroke, Boxes > Pose boxes along the last stroke (5.3.1.8-9).
//   {"action": "align", "view": V, "parts": [NAME, ...], "stroke": [[x, y], ...]}
//       select a chain, a stroke, Boxes > Align selected boxes to the last
//       stroke (the spline of 5.3.1.7, e.g. legs in the side view).
// Steps of the template system (thesis chapter 3):
//   {"action": "model", "template": "cgal:NAME" or a path, "view": "AZIMUTH,ELEVATION",
//    "method": "lme|mvc|arap", "strokes": [[[x, y], ...], ...]}
//       the strokes drawn in the sketch pane (1024 x 1024) over the template
//       in its view, Template > Model from sketch (model_from_sketch.h).
// Steps of the hybrid system (thesis chapter 4), parts named by the step that
// made them; strokes in front-view pixels of the 1024 px sketch pane:
//   {"action": "primitive", "part": NAME, "type": "cylinder|ellipsoid|box", "stroke": [[x, y], ...],
//    "radius": R, "level": L}
//       Hybrid > a primitive tool, the stroke (primitiveFromStroke), connected
//       to the primitive its end touches (4.3.1.3); radius (px) and
//       subdivision level as the dock's.
//   {"action": "section", "part": NAME, "control": K (-1: every one), "su": A, "sv": B, "theta_deg": T}
//       the section editor: the ellipse at a spine control (eq 4.2-4.3; su
//       across the stroke in the view plane, sv in depth).
//   {"action": "mirror", "parts": [NAME, ...], "names": [NEW, ...]}
//       select the parts, Hybrid > Mirror: across the symmetry plane of the
//       first primitive not selected.
//   {"action": "union"}
//       Hybrid > Build base mesh (the watertight union, CGAL corefinement).
//   {"action": "relief", "pattern": "abdominals|emblem", "size": PX, "light": [x, y, z],
//    "method": "height-lm|yang-han|tsai-shah", "height_scale": S}
//       Hybrid > Open photo, Compute relief: the photo is the pattern's height
//       (patternHeight) rendered under the light, a stand-in for the thesis's
//       photographs; shape from shading reads its height back (4.3.2.1).
//   {"action": "paint", "at": [x, y], "radius": R}
//       Hybrid > Paint detail region, a click at a front-view pixel: a
//       geodesic disk of R px about the nearest front vertex (the first
//       click is the relief's centre).
//   {"action": "transfer", "scale": S}
//       Hybrid > Transfer detail (4.3.2.2): the relief onto the painted region.
// Every step counts the user actions it stands for (each stroke, each click
// or command) and is timed.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/core/camera.h"
#include "workbench/project/project.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/sfs/shape_from_shading.h"

namespace sb {

struct ScenarioStep {
  std::string action;
  nlohmann::json args; // the step's object, as in the file
};

struct Scenario {
  std::string name, title, system, thesisFigures, generator;
  std::vector<ScenarioStep> steps;
};

// Validates as it reads: the format and version, every step's action and its
// fields (a part named before it is drawn, a stroke of fewer than two points,
// an unknown view or operation); throws sb::Error (FileFormat) naming the step.
Scenario scenarioFromJson(const nlohmann::json& j);
Scenario loadScenario(const std::string& path); // errors prefixed with the path

// The shipped scenarios' files (datasets/scenarios/*.json), sorted by name.
std::vector<std::string> shippedScenarioFiles();
// A shipped scenario by name, or a path to a scenario file.
Scenario findScenario(const std::string& nameOrPath);

struct ScenarioStepResult {
  std::string action, summary;
  int userActions = 0;
  double ms = 0;
};

struct ScenarioRun {
  std::vector<BoxPart> parts;   // Sketch-to-Box scenarios: the boxy character
  std::vector<std::string> partNames;
  TriMesh character;            // all parts' surfaces together (world frame, pixel units)
  std::vector<ScenarioStepResult> steps;
  int userActions = 0;
  double totalMs = 0;
  int closedParts = 0;          // parts whose surface is closed and manifold
  int roots = 0;                // parts joined to none: 1 for one tree
  // Template scenarios: the model, and its overlap with the sketch and the strokes' fit (modelling_metrics.h).
  bool modelled = false;
  double iou = 0, fitMeanPx = 0;
  int flippedFaces = 0; // faces of the model turned over against the template (sketchbench model's flipped_faces);
                        // hybrid: faces the detail transfer turned over against the base surface under them
  ModelFrame frame; // the character's upright frame, for front and side views (the template's)
  // Hybrid scenarios: the primitives (named in partNames), whether their union was built, the vertices detail moved.
  std::vector<PrimitiveSpec> primitives;
  bool unioned = false;  // hybrid: the union was built; Sketch-to-Box: the parts' union is a closed manifold
  int unionComponents = 0;  // Sketch-to-Box: the pieces of the parts' union (1: the joints all meet)
  std::string unionFailure; // Sketch-to-Box: why the union could not be built, when it could not
  int detailed = 0;
  double reliefNormalErrorDeg = -1; // the last relief's normals against the photo's own height (-1: none)
};

// A relief step's photo as the workbench opens it (8-bit grey, 0 outside the
// object, every object pixel at least 1), the height it was rendered from,
// and the shape-from-shading options and height scale the step chooses.
struct ScenarioRelief {
  cv::Mat photo, truth;
  ShapeFromShadingOptions options;
  double heightScale = 1;
};
ScenarioRelief scenarioRelief(const nlohmann::json& reliefStep);

// The camera of a front (azimuth 0) or side (90) view of the run's character, in its upright frame.
Camera scenarioViewCamera(const ScenarioRun& run, double azimuthDeg, int size);

// Runs the steps in order (`stepLimit` > 0: only the first so many). Throws
// sb::Error naming the step that failed.
ScenarioRun runScenario(const Scenario& scenario, const ProgressFn& progress = {}, int stepLimit = 0);

} // namespace sb
