// Crash-safe saving (issue 7, item 4): SIGKILL in the middle of saving a large
// project, many times at random moments; the project file must always load as
// one of the two versions being saved.
#include <gtest/gtest.h>

#include "evaluation/crash_safety.h"
#include "tests/test_util.h"

TEST(CrashSafety, KillDuringSaveNeverTearsTheProject) {
  sb::test::TempDir dir;
  const sb::KillDuringSaveStats s = sb::killDuringSaveTrials(dir.file(""), 40, 1500, 11);
  EXPECT_EQ(s.trials, 40);
  EXPECT_EQ(s.failures, 0) << s.firstFailure;
  EXPECT_EQ(s.intact, 40);
  EXPECT_GT(s.projectMb, 0.3); // large enough that a kill lands inside a write
  EXPECT_GT(s.interruptedSaves, 0); // some kills did land mid-save (a temporary file was left behind)
  RecordProperty("interrupted_saves", s.interruptedSaves);
  std::printf("kill-during-save: %d trials, %d intact, %d interrupted saves, %.2f MB, %.1f ms per save\n", s.trials, s.intact, s.interruptedSaves, s.projectMb, s.meanSaveMs);
}
