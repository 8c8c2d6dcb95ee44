// libFuzzer target "pgm": centibug::LoadRosMap on a fixed valid map .yaml whose PGM image is the
// bytes.
// The reader itself is in fuzz_entry.h (shared with tests/fuzz_regression_test.cc); see
// docs/fuzzing.md for what counts as a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return centibug::fuzz::RunFuzzerInput(centibug::fuzz::PgmInput, "pgm", data, size);
}
