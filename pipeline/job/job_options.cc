#include "pipeline/job/job_options.h"

namespace surfcap {

JobOptions DefaultAnalyzeJob() {
  JobOptions job;
  job.robot.enabled = true;
  job.robot.robot = BuiltInRobot("ur5");
  return job;
}

}  // namespace surfcap
