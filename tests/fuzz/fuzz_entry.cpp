// libFuzzer entry point of one target (SB_FUZZ_TARGET, set per executable by
// tests/fuzz/CMakeLists.txt): built with clang and -fsanitize=fuzzer by ./run fuzz.
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sb::fuzz::runTarget(SB_FUZZ_TARGET, data, size);
  return 0;
}
