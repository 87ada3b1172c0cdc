// assimp and PCL are loaded only when a file needs them. Each library-backed reader is a small shared
// module next to the surfcap program (libsurfcap_assimp_reader.so, libsurfcap_pcl_reader.so) that
// LoadMeshWithAssimp and LoadCloudWithPcl (load_surface.h) open with dlopen; they run in the parser's
// child process (isolated_parse.h), so surfcap itself never maps the libraries. Measured here: a
// process linked with PCL (and through it VTK and 50 more libraries) takes ~54 ms to start, one
// without it ~10 ms; binary STL and XYZ, the common inputs, need neither library.
#pragma once

#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/surface/surface_samples.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/input_validation.h"

namespace surfcap {

/// What every reader module exports under the C name kReaderEntryPoint: reads `path` (its bytes are
/// `data`, validated as `info`) into `out`, in metres (coordinates times `metres_per_unit`), and returns 0;
/// or returns an ExitCode (pipeline/io/errors.h) with surfcap's one-line message in `error`; or -1 for any
/// other exception, with its what().
using ReaderEntryPoint = int (*)(const std::string& path, const std::string& data, const InputInfo& info,
                                 double metres_per_unit, SurfaceSamples& out, std::string& error);
inline constexpr char kReaderEntryPoint[] = "surfcap_read_surface";

struct CadMeshOptions;  // load_surface.h
/// The CAD module's (libsurfcap_occt_reader.so) entry point, kCadReaderEntryPoint: reads and
/// tessellates `path` into `out` (metres, with the exact values per vertex), with the same returns.
using CadReaderEntryPoint = int (*)(const std::string& path, const InputInfo& info,
                                    const CadMeshOptions& options, SurfaceSamples& out, std::string& error);
inline constexpr char kCadReaderEntryPoint[] = "surfcap_read_cad";
/// The CAD module's projection, kCadProjectorEntryPoint: each query point (m, the part frame the
/// reader gives) onto the nearest face of `path`'s shape, the hinted face first (ReadCad's face
/// indices; -1: none): `out` holds per query the point on the face, its exact values and the face
/// (-1, exact undefined: none takes it), with the same returns.
using CadProjectorEntryPoint = int (*)(const std::string& path, const InputInfo& info,
                                       const std::vector<Eigen::Vector3d>& queries_m,
                                       const std::vector<int>& face_hints, SurfaceSamples& out,
                                       std::string& error);
inline constexpr char kCadProjectorEntryPoint[] = "surfcap_project_cad";

/// The body of a module's entry point: runs `read` (which returns the SurfaceSamples) and reports its
/// errors as ReaderEntryPoint says. std::bad_alloc goes through: the parser's child reports running
/// out of its memory limit (isolated_parse.h).
template <typename Read>
int CallReader(const Read& read, SurfaceSamples& out, std::string& error) {
  try {
    out = read();
    return 0;
  } catch (const SurfcapError& e) {
    error = e.what();
    return e.code();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    error = e.what();
    return -1;
  }
}

/// The module file `file_name` (e.g. "libsurfcap_pcl_reader.so"): the one in the running program's
/// directory, else the one in the build tree this surfcap was built in (test programs live
/// elsewhere). Empty if neither exists.
std::string FindReaderModule(const std::string& file_name);

/// The entry point `symbol` of the module `file_name`, opened once per process. Throws
/// SurfcapError(kExitInternal) naming `path` and the module when it is missing or cannot be opened.
void* ModuleEntry(const std::string& file_name, const char* symbol, const std::string& path);

/// Opens the module `file_name` (once per process) and reads `path` with it. Throws what the module
/// reports (an InputError naming `path` for a file it cannot read), or SurfcapError(kExitInternal)
/// naming the module when it is missing or cannot be opened.
SurfaceSamples ReadWithModule(const std::string& file_name, const std::string& path, const std::string& data,
                              const InputInfo& info, double metres_per_unit);

}  // namespace surfcap
