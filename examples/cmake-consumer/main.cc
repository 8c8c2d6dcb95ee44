// Loads a scenario file, runs it with its own planner and prints the outcome and the trace
// hash (the same 16 hex digits as "trace_hash" in `centibug run`'s result.json).
#include <centibug/errors.h>
#include <centibug/scenario.h>
#include <centibug/simulator.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml\n", argv[0]);
    return 1;
  }
  try {
    centibug::LoadOptions options;  // `data:` paths: $CENTIBUG_DATA, else ../shared/data
    if (const char* data = std::getenv("CENTIBUG_DATA")) options.data_dir = data;
    const centibug::ScenarioDef scenario = centibug::LoadScenario(argv[1], options);
    const centibug::World world = centibug::BuildWorld(scenario);
    const centibug::Trace trace = centibug::RunScenario(scenario, world);
    std::printf("%s: %s after %zu steps, trace_hash %016" PRIx64 "\n", scenario.name.c_str(),
                centibug::OutcomeName(trace.outcome), trace.frames.size(),
                centibug::TraceHash(trace));
    return trace.outcome == centibug::Outcome::kReached ? 0 : 2;
  } catch (const centibug::InputError& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
}
