#pragma once
// Mesh collections for the retrieval index: a data set spec
// (psb:DIR, cgal) as the index's model list, the mesh loader that reads them,
// and query drawings read from a sketch JSON or an image.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/retrieval/sketch_index.h"

namespace sb {

// Throws sb::Error for an unknown spec or a broken collection (shape_sets.h).
// Besides the mesh sets (psb:DIR, makehuman:DIR, cgal), "variants:N" is N
// generated variants of the labelled CGAL meshes (the scale run: a
// collection of any size without files): variant i is base mesh i mod B,
// seeded by i, stretched by 0.8-1.25 along each axis, bent about its vertical
// axis by up to 20 degrees over its height and turned by up to 30 degrees;
// its class is the base's. Its file is the pseudo-path "variant:BASE#i".
// Each model's upright frame comes from the data set's convention:
// PSB and MakeHuman are Y-up, front +Z; the CGAL set's exceptions (the man
// and the mannequin-devil are Z-up, ...) are in datasets/default/cgal_frames.json;
// a frames.json beside a collection's meshes overrides, model by model.
std::vector<ModelSource> modelCollection(const std::string& spec, int maxClasses = 0);
// The frame of one mesh file by the same rules (a file in the CGAL cache, a frames.json beside it).
ModelFrame modelFrameOfFile(const std::string& file);
// The same without frames (every model Y-up, front +Z).
std::vector<ModelSource> modelCollectionUnframed(const std::string& spec, int maxClasses = 0);

// A frames file: {"format": "sketchbench-frames", "version": 1,
// "models": {"man": {"up": "+Z", "front": "-Y"}, ...}} keyed by file stem.
// Throws sb::Error (FileFormat) naming the file and the model.
std::map<std::string, ModelFrame> readModelFrames(const std::string& path);
// Writes such a file (atomically); `about` goes into its "about" field.
void writeModelFrames(const std::string& path, const std::map<std::string, ModelFrame>& frames, const std::string& about);

// Reads a model's file through the project's mesh I/O (workbench/filters/mesh_io.h),
// or generates a "variant:BASE#i" (base meshes read once and kept).
MeshLoader fileMeshLoader();
// The variant of `base` for seed i (what fileMeshLoader returns for "variant:BASE#i").
TriMesh meshVariant(const TriMesh& base, std::uint64_t seed);

// The query drawing of a file: a sketch JSON (its strokes, fitted like the
// views) or an image (PNG, GIF, PGM, ...: cropped to its ink and fitted).
cv::Mat queryDrawing(const std::string& path, const IndexParams& params);

} // namespace sb
