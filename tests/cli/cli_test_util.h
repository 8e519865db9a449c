#pragma once
// What the CLI end-to-end tests share: running sketchbench as a real process
// (stdout, stderr, exit status) and the CGAL demo meshes.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/wait.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/file_util.h"
#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "datasets/makehuman.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "algorithms/core/mesh_validation.h"
#include "tests/test_util.h"

namespace sb::cli_test {

struct CliRun {
  int status = -1;
  std::string out, err;
};

// Runs sketchbench with `args` (a fixed, test-controlled string), capturing
// stdout and stderr; `withoutDisplay` runs it with DISPLAY unset.
inline CliRun sketchbench(const std::string& args, const sb::test::TempDir& dir, bool withoutDisplay = false) {
  const std::string errFile = dir.file("stderr.txt");
  const std::string cmd = std::string(withoutDisplay ? "env -u DISPLAY " : "") + SB_CLI + " " + args + " 2>" + errFile;
  CliRun r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0) r.out.append(buf.data(), n);
  const int st = pclose(pipe.release());
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = sb::readFile(errFile);
  return r;
}

inline std::string cgal(const std::string& name) { return std::string(SB_SOURCE_DIR) + "/datasets/cache/cgal/" + name; }

#define SB_REQUIRE_CGAL() \
  if (!fs::exists(cgal("man.off"))) GTEST_SKIP() << "CGAL demo meshes absent: run ./run setup"

} // namespace sb::cli_test

namespace fs = std::filesystem;
using nlohmann::json;
using sb::cli_test::CliRun;
using sb::cli_test::cgal;
using sb::cli_test::sketchbench;
