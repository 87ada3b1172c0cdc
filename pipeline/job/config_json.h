// The effective configuration of a job as a configuration file (the schema of pipeline/job/config.h).
#pragma once

#include <string>

#include "pipeline/job/job_options.h"

namespace surfcap {

/// The effective configuration of `job`, as a JSON document ApplyConfig accepts (lengths in mm,
/// angles in degrees, 12 significant digits).
std::string ConfigJson(const JobOptions& job);

}  // namespace surfcap
