#include "tests/fuzz/fuzz_targets.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include "algorithms/boxes/box_io.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_util.h"
#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "algorithms/core/sketch.h"
#include "algorithms/retrieval/sketch_index.h"
#include "datasets/makehuman.h"
#include "datasets/shape_sets.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace fs = std::filesystem;

namespace sb::fuzz {

namespace {

// A scratch folder of this process (readers that take paths get a file in it).
const fs::path& scratch() {
  static const fs::path dir = [] {
    const char* shm = "/dev/shm";
    fs::path d = fs::path(fs::exists(shm) ? shm : fs::temp_directory_path()) / ("sb-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string writeScratch(const std::string& name, const std::string& bytes) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p.string();
}

using Target = std::function<void(const std::string&)>;

const std::map<std::string, Target>& targets() {
  static const std::map<std::string, Target> t = [] {
    std::map<std::string, Target> m;
    for (const char* ext : {"obj", "off", "ply", "stl", "vtp"})
      m[std::string("mesh_") + ext] = [ext](const std::string& b) { (void)readMesh(writeScratch(std::string("in.") + ext, b)); };
    m["sketch"] = [](const std::string& b) { (void)sketchFromString(b); };
    m["session"] = [](const std::string& b) { (void)loadSession(writeScratch("in.json", b)); };
    m["project"] = [](const std::string& b) { (void)projectFromString(b, scratch().string()); };
    for (const char* ext : {"png", "gif", "pgm"})
      m[std::string("image_") + ext] = [ext](const std::string& b) { (void)readImage(writeScratch(std::string("in.") + ext, b), ImageReadMode::Gray8); };
    m["cla"] = [](const std::string& b) { (void)parseClaFile(b); };
    m["mh_target"] = [](const std::string& b) { (void)readTarget(writeScratch("in.target", b), 19158); };
    m["mh_skel"] = [](const std::string& b) {
      MakeHumanData d;
      parseMhskel(b, "in.mhskel", 19158, d);
    };
    m["mh_weights"] = [](const std::string& b) { (void)parseMhw(b, "in.mhw", 19158, {"root", "spine01", "neck01", "head"}); };
    m["boxes"] = [](const std::string& b) { (void)loadBoxCorners(writeScratch("in.json", b)); };
    m["index"] = [](const std::string& b) { (void)parseIndex(b, "in.sbidx"); };
    return m;
  }();
  return t;
}

} // namespace

const std::vector<std::string>& targetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [k, v] : targets()) n.push_back(k);
    return n;
  }();
  return names;
}

bool runTarget(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const auto it = targets().find(name);
  if (it == targets().end()) throw std::invalid_argument("unknown fuzz target '" + name + "'");
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    it->second(bytes);
    return true;
  } catch (const Error&) {
    return false; // refused cleanly: what a reader must do with bad input
  }
}

} // namespace sb::fuzz
