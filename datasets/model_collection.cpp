#include "datasets/model_collection.h"

#include <filesystem>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/sketch.h"
#include "datasets/shape_sets.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace sb {

std::vector<ModelSource> modelCollection(const std::string& spec, int maxClasses) {
  const MeshSet set = loadMeshSet(spec, maxClasses);
  std::vector<ModelSource> out;
  for (std::size_t i = 0; i < set.files.size(); ++i) {
    const int c = set.classes[i];
    out.push_back({std::filesystem::path(set.files[i]).stem().string(), set.files[i], set.classNames[static_cast<std::size_t>(c)], c});
  }
  return out;
}

MeshLoader fileMeshLoader() {
  return [](const ModelSource& s) { return readMesh(s.file); };
}

cv::Mat queryDrawing(const std::string& path, const IndexParams& params) {
  if (fileExtension(path) == "json") {
    Sketch sketch;
    try {
      sketch = sketchFromString(readFile(path));
    } catch (const Error& e) {
      throw Error(e.code(), path + ": " + e.what());
    }
    return sketchDrawing(sketch, params);
  }
  try {
    return normalizeDrawingImage(readImage(path, ImageReadMode::Gray8), params.views.size, params.lines.fill);
  } catch (const Error& e) {
    throw Error(e.code(), std::string(e.what()).find(path) == std::string::npos ? path + ": " + e.what() : e.what());
  }
}

} // namespace sb
