// libFuzzer target "eth_tracks": centibug::LoadEthTracks on the bytes as an ETH BIWI track file,
// then MakeCrowd and a few motion samples.
// The reader itself is in fuzz_entry.h (shared with tests/fuzz_regression_test.cc); see
// docs/fuzzing.md for what counts as a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return centibug::fuzz::RunFuzzerInput(centibug::fuzz::EthTracksInput, "eth_tracks", data, size);
}
