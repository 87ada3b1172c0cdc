// surfcap's own XYZ reader.
#include <cstdint>
#include <string>

#include "pipeline/io/errors.h"
#include "pipeline/io/load_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    surfcap::ParseXyz("f.xyz", std::string(reinterpret_cast<const char*>(data), size), 1e-3);
  } catch (const surfcap::SurfcapError&) {
  }
  return 0;
}
