#include "pipeline/io/reader_modules.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/load_surface.h"

namespace surfcap {
std::string FindReaderModule(const std::string& file_name) {
  namespace fs = std::filesystem;
  for (const fs::path& dir : {fs::path(RunningProgramPath()).parent_path(), fs::path(SURFCAP_MODULE_DIR)}) {
    const fs::path path = dir / file_name;
    std::error_code error;
    if (fs::is_regular_file(path, error)) return path.string();
  }
  return "";
}

// The entry point `symbol` of the module `file_name`, opened once per process.
void* ModuleEntry(const std::string& file_name, const char* symbol, const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, void*> opened;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = opened.find(file_name + ":" + symbol);
  if (it != opened.end()) return it->second;
  const std::string module = FindReaderModule(file_name);
  if (module.empty()) {
    throw SurfcapError(kExitInternal, path + ": cannot read it: surfcap's reader module " + file_name +
                                          " is missing (looked next to the program and in " +
                                          SURFCAP_MODULE_DIR + "); rebuild surfcap");
  }
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: the process ends first
  void* entry = handle ? ::dlsym(handle, symbol) : nullptr;
  if (!entry) {
    const char* why = ::dlerror();
    throw SurfcapError(kExitInternal, path + ": cannot read it: cannot open surfcap's reader module " +
                                          module + ": " + (why ? why : "no entry point"));
  }
  return opened.emplace(file_name + ":" + symbol, entry).first->second;
}

namespace {

SurfaceSamples Reported(int code, SurfaceSamples out, const std::string& error) {
  if (code == 0) return out;
  if (code < 0) throw std::runtime_error(error);
  throw SurfcapError(static_cast<ExitCode>(code), error);
}

}  // namespace

SurfaceSamples ReadWithModule(const std::string& file_name, const std::string& path, const std::string& data,
                              const InputInfo& info, double metres_per_unit) {
  const auto read = reinterpret_cast<ReaderEntryPoint>(ModuleEntry(file_name, kReaderEntryPoint, path));
  SurfaceSamples out;
  std::string error;
  const int code = read(path, data, info, metres_per_unit, out, error);
  return Reported(code, std::move(out), error);
}

SurfaceSamples LoadCadWithOcct(const std::string& path, const InputInfo& info,
                               const CadMeshOptions& options) {
  const auto read = reinterpret_cast<CadReaderEntryPoint>(
      ModuleEntry("libsurfcap_occt_reader.so", kCadReaderEntryPoint, path));
  SurfaceSamples out;
  std::string error;
  const int code = read(path, info, options, out, error);
  return Reported(code, std::move(out), error);
}

SurfaceSamples ProjectWithOcct(const std::string& path, const InputInfo& info,
                               const std::vector<Eigen::Vector3d>& queries_m,
                               const std::vector<int>& face_hints) {
  const auto project = reinterpret_cast<CadProjectorEntryPoint>(
      ModuleEntry("libsurfcap_occt_reader.so", kCadProjectorEntryPoint, path));
  SurfaceSamples out;
  std::string error;
  const int code = project(path, info, queries_m, face_hints, out, error);
  return Reported(code, std::move(out), error);
}

SurfaceSamples LoadMeshWithAssimp(const std::string& path, const std::string& data, const InputInfo& info,
                                  double metres_per_unit) {
  return ReadWithModule("libsurfcap_assimp_reader.so", path, data, info, metres_per_unit);
}

SurfaceSamples LoadCloudWithPcl(const std::string& path, const InputInfo& info, double metres_per_unit) {
  return ReadWithModule("libsurfcap_pcl_reader.so", path, std::string(), info, metres_per_unit);
}

}  // namespace surfcap
