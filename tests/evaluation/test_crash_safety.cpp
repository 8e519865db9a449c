// Crash-safe saving: SIGKILL in the middle of saving a large
// project, many times at random moments; the project file must always load as
// one of the two versions being saved.
#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define SB_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SB_TEST_UNDER_ASAN 1
#endif
#endif
#ifndef SB_TEST_UNDER_ASAN
#define SB_TEST_UNDER_ASAN 0
#endif

#include "evaluation/crash_safety.h"
#include "tests/test_util.h"

TEST(CrashSafety, KillDuringSaveNeverTearsTheProject) {
  sb::test::TempDir dir;
  const sb::KillDuringSaveStats s = sb::killDuringSaveTrials(dir.file(""), 40, 1500, 11);
  EXPECT_EQ(s.trials, 40);
  EXPECT_EQ(s.failures, 0) << s.firstFailure;
  EXPECT_EQ(s.intact, 40);
  EXPECT_GT(s.projectMb, 0.3); // large enough that a kill lands inside a write
#if SB_TEST_UNDER_ASAN
  // Under AddressSanitizer a save spends most of its time (250 ms, not 5)
  // building the text before the temporary file exists, so random kills seldom
  // land inside the write itself: the project is still checked after each.
#else
  EXPECT_GT(s.interruptedSaves, 0); // some kills did land mid-save (a temporary file was left behind)
#endif
  RecordProperty("interrupted_saves", s.interruptedSaves);
  std::printf("kill-during-save: %d trials, %d intact, %d interrupted saves, %.2f MB, %.1f ms per save\n", s.trials, s.intact, s.interruptedSaves, s.projectMb, s.meanSaveMs);
}
