// The strict JSON reader alone: never crashes, and what it accepts reads back the same after being
// written again (WriteJson: strings escaped, numbers in shortest round-trip form).
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "pipeline/io/json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  surfcap::JsonValue v;
  try {
    v = surfcap::ParseJson(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
    return 0;
  }
  const std::string once = surfcap::WriteJson(v);
  if (surfcap::WriteJson(surfcap::ParseJson(once)) != once) std::abort();
  return 0;
}
