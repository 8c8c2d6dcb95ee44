// libFuzzer target "movingai_map": centibug::LoadMovingAiMap on the bytes as a .map file, then one
// octile search corner to corner.
// The reader itself is in fuzz_entry.h (shared with tests/fuzz_regression_test.cc); see
// docs/fuzzing.md for what counts as a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return centibug::fuzz::RunFuzzerInput(centibug::fuzz::MovingAiMapInput, "movingai_map", data,
                                        size);
}
