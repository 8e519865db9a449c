#include "datasets/shape_sets.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "algorithms/core/error.h"
#include "datasets/dataset_paths.h"

namespace sb {

namespace fs = std::filesystem;

std::string shapeClassOf(const std::string& kind, const std::string& name) {
  std::smatch m;
  if (kind == "mpeg7") {
    static const std::regex re(R"(^(.+)-([0-9]+)\.gif$)", std::regex::icase);
    return std::regex_match(name, m, re) ? m[1].str() : "";
  }
  if (kind == "kimia99") {
    static const std::regex re(R"(^trainimage([0-9]+)_([0-9]+)\.png$)", std::regex::icase);
    return std::regex_match(name, m, re) ? m[1].str() : "";
  }
  if (kind == "tari") {
    static const std::regex re(R"(^obj([0-9]+)_([0-9]+)\.png$)", std::regex::icase);
    return std::regex_match(name, m, re) ? m[1].str() : "";
  }
  throw Error(ErrorCode::InvalidArgument, "unknown shape set kind '" + kind + "' (mpeg7, kimia99, tari)");
}

ShapeSet loadShapeSet(const std::string& spec, int maxClasses) {
  const DatasetLocation loc = resolveDataset(spec);
  ShapeSet s;
  s.name = loc.name;
  s.folder = loc.path;
  (void)shapeClassOf(s.name, ""); // refuses kinds that are not shape sets
  std::map<std::string, std::vector<std::string>> byClass;
  for (const auto& e : fs::directory_iterator(loc.path)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const std::string cls = shapeClassOf(s.name, name);
    if (!cls.empty()) byClass[cls].push_back(e.path().string());
  }
  if (byClass.empty()) throw Error(ErrorCode::FileNotFound, loc.path + ": no " + s.name + " shapes (file names as the data set names them)");
  std::vector<std::string> names;
  for (const auto& [c, f] : byClass) names.push_back(c);
  if (s.name != "mpeg7") // numbered classes in numeric order
    std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) { return std::stoi(a) < std::stoi(b); });
  for (const std::string& c : names) {
    if (maxClasses > 0 && static_cast<int>(s.classNames.size()) >= maxClasses) break;
    std::vector<std::string> files = byClass[c];
    std::sort(files.begin(), files.end());
    const int id = static_cast<int>(s.classNames.size());
    s.classNames.push_back(c);
    for (const auto& f : files) {
      s.files.push_back(f);
      s.classes.push_back(id);
    }
  }
  return s;
}

} // namespace sb
