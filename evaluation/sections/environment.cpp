// Report section "environment": the machine and the library versions every
// figure of the report was measured with.
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include <Eigen/Core>
#include <opencv2/core/version.hpp>
#include <vtkVersion.h>

#include "evaluation/report.h"

#ifndef SB_SOURCE_DIR
#error "SB_SOURCE_DIR must be defined by the build"
#endif

namespace sb {

namespace {

// "key : value" (/proc) or "KEY=value" / KEY="value" (/etc/os-release) lines.
std::string procField(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, key.size(), key) == 0) {
      auto colon = line.find_first_of(":=");
      if (colon == std::string::npos) continue;
      std::string v = line.substr(colon + 1);
      v.erase(0, v.find_first_not_of(" \t\""));
      while (!v.empty() && v.back() == '"') v.pop_back();
      return v;
    }
  return "unknown";
}

} // namespace

// The commit the binary's source tree is at (a fixed command, no user input).
std::string sourceCommit() {
  const std::string cmd = std::string("git -C '") + SB_SOURCE_DIR + "' rev-parse --short HEAD 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return "unknown";
  char buf[64] = {0};
  if (!std::fgets(buf, sizeof(buf), pipe.get())) return "unknown";
  std::string s(buf);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

std::string machineSummary() {
  return procField("/proc/cpuinfo", "model name") + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " +
         procField("/proc/meminfo", "MemTotal") + " memory";
}

SectionResult environmentSection(const ReportContext&) {
  ResultsTable t;
  t.name = "machine";
  t.title = "Machine and libraries";
  t.source = "sketchbench report";
  t.addColumn("item").addColumn("value");
  auto row = [&](const std::string& k, const std::string& v) { t.addRow({{"item", k}, {"value", v}}); };
  row("cpu", procField("/proc/cpuinfo", "model name"));
  row("cores", std::to_string(std::thread::hardware_concurrency()));
  row("memory", procField("/proc/meminfo", "MemTotal"));
  row("os", procField("/etc/os-release", "PRETTY_NAME"));
  row("compiler", std::string("gcc/clang ") + __VERSION__);
  row("build type", SB_BUILD_TYPE);
  row("VTK", vtkVersion::GetVTKVersion());
  row("Qt", SB_QT_VERSION);
  row("Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                   std::to_string(EIGEN_MINOR_VERSION));
  row("OpenCV", CV_VERSION);
  row("PCL", SB_PCL_VERSION);
  row("CGAL", SB_CGAL_VERSION);
  row("Ceres", SB_CERES_VERSION);
  row("FLANN", SB_FLANN_VERSION);
  row("git commit", sourceCommit());
  {
    const std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
    row("date", buf);
  }
  SectionResult r;
  r.summary = "Every timing below was measured on this machine, in this build.";
  r.tables.push_back(t);
  return r;
}

} // namespace sb
