#pragma once
// Crash safety of project saves: a child process saves a
// large project over and over, alternating two versions, and is killed with
// SIGKILL at a random moment (every other trial: as soon as a save's
// temporary file exists, so that kills land inside writes even on a loaded
// machine); after each kill the project file must load and
// be one of the two versions, never a torn mix. Linux (fork/kill).
#include <cstdint>
#include <string>

namespace sb {

struct KillDuringSaveStats {
  int trials = 0;
  int intact = 0;       // the file loaded and was version A or B
  int failures = 0;     // unreadable, torn or missing
  int interruptedSaves = 0; // kills that left a temporary file behind (the save was in flight)
  double projectMb = 0; // size of one saved project
  double meanSaveMs = 0;
  std::string firstFailure;
};

// `dir` must exist and be writable; `primitives` sizes the project (about 1 KB each).
KillDuringSaveStats killDuringSaveTrials(const std::string& dir, int trials, int primitives = 4000, std::uint64_t seed = 7);

} // namespace sb
