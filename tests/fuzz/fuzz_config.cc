// The configuration file: JSON reader and every key's checks.
#include <cstdint>
#include <string>

#include "pipeline/io/errors.h"
#include "pipeline/job/config.h"
#include "pipeline/job/config_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  surfcap::JobOptions job = surfcap::DefaultAnalyzeJob();
  try {
    surfcap::ApplyConfig("f.json", std::string(reinterpret_cast<const char*>(data), size), job);
    (void)surfcap::ConfigJson(job);
  } catch (const surfcap::SurfcapError&) {
  }
  return 0;
}
