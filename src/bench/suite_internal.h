// Pieces of the suite loader (internal).
#pragma once

#include <string>
#include <vector>

#include "centibug/bench.h"
#include "yaml/strict_yaml.h"

namespace centibug::bench::internal {

/// Files matching `pattern` (`*` and `?` in the last component only), sorted by name.
/// A pattern without wildcards names one file, which must exist. Fails at `field`.
std::vector<std::string> ExpandGlob(const std::string& pattern,
                                    const strict_yaml::Field& field);

/// One `movingai:` entry: expands its maps and sampled rows into `suite` (cases and skipped
/// rows).
void ParseMovingAiEntry(const strict_yaml::Field& entry, const LoadOptions& options,
                        Suite* suite);

}  // namespace centibug::bench::internal
