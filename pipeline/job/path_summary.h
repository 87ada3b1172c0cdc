// NAME_path_summary.json and the opening of a path run's report (pipeline/job/path_job.h).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "pipeline/job/path_job.h"

namespace surfcap {

/// NAME_path_summary.json: the path's source, robot and branch, counts, length, feeds, the
/// velocity-only times, feasibility, the events (at most 200, with positions), the timing block
/// (timed or why not) and, for --raster best, every angle.
nlohmann::ordered_json PathSummaryJson(const PathJobResult& r, const PathJobOptions& po,
                                       const std::vector<PathPointInBase>& path, const RobotModel& robot);

/// The report's opening for a path run: cycle, machining and link times, machining time by what binds,
/// the velocity-only time, the length, the points reached and the first events.
nlohmann::ordered_json PathLead(const PathJobResult& r);

}  // namespace surfcap
