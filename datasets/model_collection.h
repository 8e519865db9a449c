#pragma once
// Mesh collections for the retrieval index (issue 4): a data set spec
// (psb:DIR, cgal) as the index's model list, the mesh loader that reads them,
// and query drawings read from a sketch JSON or an image.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/retrieval/sketch_index.h"

namespace sb {

// Throws sb::Error for an unknown spec or a broken collection (shape_sets.h).
std::vector<ModelSource> modelCollection(const std::string& spec, int maxClasses = 0);

// Reads a model's file through the project's mesh I/O (workbench/filters/mesh_io.h).
MeshLoader fileMeshLoader();

// The query drawing of a file: a sketch JSON (its strokes, fitted like the
// views) or an image (PNG, GIF, PGM, ...: cropped to its ink and fitted).
cv::Mat queryDrawing(const std::string& path, const IndexParams& params);

} // namespace sb
