// The configuration file of `surfcap analyze` (JSON; a commented example is tools/example-config.json
// and `surfcap analyze --print-config` prints the effective one in the same schema).
#pragma once

#include <string>

#include "pipeline/job/job_options.h"

namespace surfcap {

/// Applies the JSON configuration in `text` (from file `path`, for messages) on top of `job`.
/// Unknown keys, wrong types and out-of-range values throw SurfcapError(kExitBadConfig) naming the
/// file, the line and the key.
void ApplyConfig(const std::string& path, const std::string& text, JobOptions& job);

/// Reads and applies a configuration file.
void ApplyConfigFile(const std::string& path, JobOptions& job);


}  // namespace surfcap
