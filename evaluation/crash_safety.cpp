#include "evaluation/crash_safety.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/project/project.h"
#include "algorithms/core/timer.h"

namespace sb {

namespace fs = std::filesystem;

namespace {

Project bigProject(const std::string& title, int primitives) {
  Project p;
  p.title = title;
  for (int i = 0; i < primitives; ++i) {
    PrimitiveSpec c;
    c.type = "cylinder";
    for (int k = 0; k < 6; ++k) c.controls.emplace_back(i + 0.125 * k, 2.0 * k, 0.5);
    c.sections = {Eigen::Vector3d(3, 2, 0.1)};
    p.primitives.push_back(c);
  }
  return p;
}

int leftoverTemps(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(".project.sbproj.tmp", 0) == 0) ++n;
  return n;
}

} // namespace

KillDuringSaveStats killDuringSaveTrials(const std::string& dir, int trials, int primitives, std::uint64_t seed) {
  if (trials < 1) throw Error(ErrorCode::InvalidArgument, "kill-during-save: at least one trial");
  const std::string path = (fs::path(dir) / "project.sbproj").string();
  const Project a = bigProject("version A", primitives), b = bigProject("version B", primitives + 1);
  saveProject(a, path);
  KillDuringSaveStats s;
  s.projectMb = static_cast<double>(fileSize(path)) / (1024.0 * 1024.0);
  {
    Timer t;
    for (int k = 0; k < 3; ++k) saveProject(k % 2 ? a : b, path);
    s.meanSaveMs = t.milliseconds() / 3;
    saveProject(a, path);
  }
  std::mt19937_64 rng(seed);
  // Kill anywhere in the first few saves: from before the first write to well past it.
  std::uniform_int_distribution<int> delayUs(0, static_cast<int>(std::max(2000.0, 3000.0 * s.meanSaveMs)));
  for (int t = 0; t < trials; ++t) {
    for (const auto& e : fs::directory_iterator(dir)) // the previous trial's leftovers
      if (e.path().filename().string().rfind(".project.sbproj.tmp", 0) == 0) fs::remove(e.path());
    const pid_t child = ::fork();
    if (child < 0) throw Error(ErrorCode::IoError, "kill-during-save: fork failed");
    if (child == 0) {
      for (int k = 0;; ++k) {
        try {
          saveProject(k % 2 ? a : b, path);
        } catch (...) {
          ::_exit(3);
        }
      }
    }
    if (t % 2 == 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(delayUs(rng)));
    } else {
      // Every other trial kills the moment a save's temporary file exists: on a
      // loaded machine random delays alone may never land inside a write.
      Timer waited;
      while (leftoverTemps(dir) == 0 && waited.milliseconds() < 10000.0) std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ++s.trials;
    s.interruptedSaves += leftoverTemps(dir) > 0;
    try {
      const Project q = loadProject(path);
      const bool isA = q.title == "version A" && static_cast<int>(q.primitives.size()) == primitives;
      const bool isB = q.title == "version B" && static_cast<int>(q.primitives.size()) == primitives + 1;
      if (isA || isB) {
        ++s.intact;
      } else {
        ++s.failures;
        if (s.firstFailure.empty()) s.firstFailure = "trial " + std::to_string(t) + ": a torn project (" + q.title + ")";
      }
    } catch (const std::exception& e) {
      ++s.failures;
      if (s.firstFailure.empty()) s.firstFailure = "trial " + std::to_string(t) + ": " + e.what();
    }
  }
  return s;
}

} // namespace sb
