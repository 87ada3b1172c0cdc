// Golden outputs: every file `surfcap analyze` and `surfcap curvature` write for meshes/wp1.stl,
// meshes/wp2.stl and a point cloud, against sizes and hashes recorded from an earlier build
// (tests/golden/outputs.txt). Refactorings must not change a byte; a change of results must be
// deliberate: re-record with SURFCAP_GOLDEN_RECORD=1 and say why in the commit.
//
// The summary is compared in a canonical form: parsed, the wall-clock timings and memory peaks removed
// ("seconds", "points_per_second", "table_mb_per_s", "peak_memory_gb", "reader_peak_memory_gb"), the run's
// temporary folder replaced by
// "<DIR>" (the program's path by "<SURFCAP>", the source tree's by "<SOURCE>"), and printed again with
// shortest round-trip numbers. Its layout may change; its values may not. The report (which has no
// timings) is compared with the same paths replaced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>

#include "geometry/surface/workpiece.h"
#include "pipeline/io/json.h"
#include "test_files.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
const std::string kSource = SURFCAP_SOURCE_DIR;
const std::string kGoldenFile = kSource + "/tests/golden/outputs.txt";

std::uint64_t Fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

void Replace(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// `v` without the wall-clock timings, at any depth.
void DropTimings(JsonValue& v) {
  auto& members = v.object;
  members.erase(std::remove_if(members.begin(), members.end(),
                               [](const auto& m) {
                                 return m.first == "seconds" || m.first == "points_per_second" ||
                                        m.first == "table_mb_per_s" || m.first == "peak_memory_gb" ||
                                        m.first == "reader_peak_memory_gb";
                               }),
                members.end());
  for (auto& m : members) DropTimings(m.second);
  for (JsonValue& element : v.array) DropTimings(element);
}

// `text` with the program's, the source tree's and the run's folder's paths replaced.
std::string WithoutPaths(std::string text, const std::string& dir) {
  Replace(text, kSurfcap, "<SURFCAP>");
  Replace(text, kSource, "<SOURCE>");
  Replace(text, dir, "<DIR>");
  return text;
}

std::string CanonicalSummary(std::string text, const std::string& dir) {
  text = WithoutPaths(text, dir);
  JsonValue summary = ParseJson(text);
  DropTimings(summary);
  return WriteJson(summary);
}

// A point cloud without normals: WP1's top grid at 2 mm, as x y z in mm.
void WriteCloud(const std::string& path) {
  WorkpieceMeshOptions options;
  options.spacing_m = 2e-3;
  options.closed = false;
  const SurfaceSamples top = MakeWorkpieceMesh(Workpiece::kWp1, options);
  std::string text;
  char line[96];
  for (const Eigen::Vector3d& p : top.positions_m) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f\n", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
    text += line;
  }
  test::WriteFile(path, text);
}

// "case/file" -> "size hash" for every output of every case.
std::map<std::string, std::string> RunCases(const test::TempDir& dir) {
  WriteCloud(dir.File("cloud.xyz"));
  const std::vector<std::pair<std::string, std::string>> inputs = {{"wp1", kSource + "/meshes/wp1.stl"},
                                                                   {"wp2", kSource + "/meshes/wp2.stl"},
                                                                   {"cloud", dir.File("cloud.xyz")}};
  std::map<std::string, std::string> found;
  for (const auto& [name, input] : inputs) {
    for (const std::string command : {"analyze", "curvature"}) {
      const std::string id = command + "-" + name, out = dir.File(id);
      const auto r = test::Run(kSurfcap + " " + command + " " + input + " -q --name " + name + " -o " + out);
      EXPECT_EQ(r.exit_code, 0) << id << ": " << r.err;
      const auto listing = test::Run("ls " + out);
      std::istringstream files(listing.out);
      for (std::string file; std::getline(files, file);) {
        std::string bytes = test::ReadFile(out + "/" + file);
        if (file.size() > 13 && file.compare(file.size() - 13, 13, "_summary.json") == 0)
          bytes = CanonicalSummary(bytes, dir.path());
        if (file.size() > 12 && file.compare(file.size() - 12, 12, "_report.html") == 0)
          bytes = WithoutPaths(bytes, dir.path());  // it has no timings
        char entry[64];
        std::snprintf(entry, sizeof entry, "%zu %016llx", bytes.size(),
                      static_cast<unsigned long long>(Fnv1a(bytes)));
        found[id + "/" + file] = entry;
      }
    }
  }
  return found;
}

TEST(GoldenOutputs, EveryFileAsRecorded) {
  test::TempDir dir;
  const std::map<std::string, std::string> found = RunCases(dir);
  if (const char* record = std::getenv("SURFCAP_GOLDEN_RECORD"); record && std::string(record) == "1") {
    std::string text =
        "# surfcap outputs: case/file, size in bytes, FNV-1a 64 hash (summary: canonical form, timings "
        "removed).\n"
        "# Recorded by tests/pipeline/golden_outputs_test.cc with SURFCAP_GOLDEN_RECORD=1.\n";
    for (const auto& [key, entry] : found) text += key + " " + entry + "\n";
    test::WriteFile(kGoldenFile, text);
    ASSERT_EQ(test::ReadFile(kGoldenFile), text) << "cannot write " << kGoldenFile;
    GTEST_SKIP() << "recorded " << found.size() << " outputs in " << kGoldenFile;
  }
  std::map<std::string, std::string> expected;
  std::istringstream in(test::ReadFile(kGoldenFile));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t space = line.find(' ');
    expected[line.substr(0, space)] = line.substr(space + 1);
  }
  ASSERT_FALSE(expected.empty()) << "no golden hashes in " << kGoldenFile;
  for (const auto& [key, entry] : expected) {
    const auto it = found.find(key);
    if (it == found.end()) {
      ADD_FAILURE() << key << ": not written";
    } else {
      EXPECT_EQ(it->second, entry) << key << " differs from the recorded output";
    }
  }
  for (const auto& [key, entry] : found)
    EXPECT_TRUE(expected.count(key)) << key << ": new output, not recorded";
}

}  // namespace
}  // namespace surfcap
