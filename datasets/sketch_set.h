#pragma once
// The modelling sketch set: full-body sketches drawn, by a seeded
// generator, from the silhouettes of characters that are not the templates:
// MakeHuman variants (when ../shared/datasets holds the MakeHuman data) and
// CGAL characters, posed and proportioned differently from the templates
// (arms raised, legs apart, limbs lengthened or thickened) and drawn as a
// person draws: the outline in several strokes with gaps, an over-sketched
// pass, wobble, at any position and scale in the canvas, sometimes with an
// interior line (a belt) that is not silhouette.
//
// The sketches are kept as files (datasets/sketch_set/, a manifest and one
// sketch JSON each); the ground-truth mesh of each is rebuilt from its recipe
// (posedTruth), since the MakeHuman-derived meshes may not be committed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct SketchRecipe {
  std::string name;
  std::string source;      // "makehuman:VARIANT" or "cgal:NAME.off"
  std::string templateSpec; // the template it is modelled from (never the source itself)
  double armDeg = 0;       // arms turned outwards (raised) about the shoulder, in the frontal plane
  double legDeg = 0;       // legs turned outwards (apart) about the hip
  double limbLength = 1;   // limbs scaled about their base (lengthened), uniformly
  double thickness = 1;    // every bone thickened about its axis
  double heightShare = 0.8; // the figure's height as a share of the canvas
  Eigen::Vector2d centre{512, 512}; // where the figure's box centre lies in the canvas
  int strokes = 4;          // the outline cut into this many strokes
  double gapPx = 8;         // largest gap left between strokes
  double wobblePx = 1.5;    // amplitude of the hand's slow wobble
  bool overSketch = true;   // one stroke drawn twice
  bool interiorLine = false; // a belt across the waist
  std::uint64_t seed = 1;
};

nlohmann::json toJson(const SketchRecipe& r);
SketchRecipe sketchRecipeFromJson(const nlohmann::json& j);

// The default recipes: `makehuman` adds the MakeHuman ones (templates:
// MakeHuman average male / female), the CGAL ones always (template: the CGAL man).
std::vector<SketchRecipe> defaultSketchRecipes(bool makehuman);

// The recipe's character, posed; `camera` (when given) is the canvas camera
// that shows it as the recipe places it. Throws sb::Error when the source is missing.
TriMesh posedTruth(const SketchRecipe& recipe, Camera* camera = nullptr);

// The sketch of a posed character seen through its canvas camera.
Sketch drawSketchOfTruth(const TriMesh& truth, const Camera& camera, const SketchRecipe& recipe);

struct SketchSetEntry {
  SketchRecipe recipe;
  std::string sketchFile; // relative to the set's folder
  Camera truthCamera;     // the canvas camera of the ground truth
};

// Generates every recipe into `dir` (sketch files and manifest.json); returns the entries written.
std::vector<SketchSetEntry> writeSketchSet(const std::string& dir, const std::vector<SketchRecipe>& recipes);
// Reads manifest.json of a set folder.
std::vector<SketchSetEntry> readSketchSet(const std::string& dir);
// The shipped set: <source>/datasets/sketch_set.
std::string shippedSketchSetDir();

} // namespace sb
