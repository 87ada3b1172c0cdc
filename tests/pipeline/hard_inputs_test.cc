// Inputs that are valid but hard: each runs through the whole job (Phases A and B) and must give the
// right per-point statuses, never a NaN or an infinity for an ok point, and a warning where the
// input is suspicious.
#include <gtest/gtest.h>

#include <sstream>

#include "../geometry/test_surfaces.h"
#include "pipeline/io/errors.h"
#include "pipeline/job/analysis_job.h"
#include "pipeline/job/config.h"
#include "test_files.h"

namespace surfcap {
namespace {

std::string Obj(const SurfaceSamples& m, double scale = 1e3) {
  std::ostringstream s;
  s.precision(17);
  for (const auto& p : m.positions_m)
    s << "v " << p.x() * scale << " " << p.y() * scale << " " << p.z() * scale << "\n";
  for (const auto& f : m.faces) s << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  return s.str();
}

SurfaceSamples Patch(int n = 41) {
  // WP1's top, 40 mm square, 1 mm: a dome, reachable by the UR5 in the paper's placement.
  return test::SampleHeightField(test::WorkpieceTop(Workpiece::kWp1), 0.02, n, true);
}

struct Outcome {
  JobResult result;
  std::string csv;
  std::map<std::string, int> status;
};

Outcome RunOn(const std::string& name, const std::string& content, const std::string& ext = ".obj") {
  test::TempDir dir;
  const std::string input = dir.File(name + ext);
  test::WriteFile(input, content);
  JobOptions job = DefaultAnalyzeJob();
  job.input = input;
  job.output_dir = dir.File("out");
  job.quiet = true;
  job.write_png = false;
  Outcome o;
  o.result = RunJob(job);
  o.csv = test::ReadFile(dir.File("out/" + name + "_points.csv"));
  std::istringstream in(o.csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const size_t a = line.find(','), b = line.find(',', a + 1);
    ++o.status[line.substr(a + 1, b - a - 1)];
    EXPECT_EQ(line.find("nan"), std::string::npos) << name << ": " << line.substr(0, 120);
    EXPECT_EQ(line.find("inf"), std::string::npos) << name << ": " << line.substr(0, 120);
  }
  return o;
}

bool Warned(const Outcome& o, const std::string& text) {
  for (const std::string& w : o.result.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(HardInputs, DuplicateVerticesAreWelded) {
  SurfaceSamples m = Patch();
  const int n = m.VertexCount();
  for (auto& f : m.faces) {  // every face gets its own copy of its first corner
    m.positions_m.push_back(m.positions_m[f[0]]);
    f[0] = static_cast<int>(m.positions_m.size()) - 1;
  }
  const Outcome o = RunOn("dup", Obj(m));
  EXPECT_EQ(o.result.points, n);
  EXPECT_EQ(o.status.at("ok"), n);
}

TEST(HardInputs, ZeroAreaSliverAndNonManifoldFaces) {
  SurfaceSamples m = Patch();
  const int n = m.VertexCount();
  m.positions_m.emplace_back(0.0005, 0.0005, m.positions_m[20 * 41 + 20].z());  // a sliver's far corner
  m.faces.push_back({20 * 41 + 20, 20 * 41 + 21, 20 * 41 + 22});                // collinear: zero area
  m.faces.push_back({20 * 41 + 20, 20 * 41 + 21, n});  // sliver, and a third face on an edge
  const Outcome o = RunOn("slivers", Obj(m));
  EXPECT_TRUE(Warned(o, "non-manifold")) << o.result.warnings.size();
  EXPECT_GT(o.status.at("ok"), n - 20);  // all but the few points next to the fin
}

TEST(HardInputs, HolesBordersAndIsolatedVertices) {
  SurfaceSamples m = Patch();
  std::vector<std::array<int, 3>> kept;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d c = (m.positions_m[f[0]] + m.positions_m[f[1]] + m.positions_m[f[2]]) / 3;
    if ((c - Eigen::Vector3d(0, 0, c.z())).norm() > 0.004) kept.push_back(f);  // an 8 mm hole in the middle
  }
  m.faces = kept;
  m.positions_m.emplace_back(0.5, 0.5, 0.5);  // referenced by no face
  const Outcome o = RunOn("holes", Obj(m));
  // assimp keeps only the vertices that faces use: the isolated one and those inside the hole go.
  EXPECT_LT(o.result.points, 41 * 41);
  EXPECT_EQ(o.status.at("ok"), o.result.points);  // the border of the hole is fitted like any other
  EXPECT_GT(o.status.at("ok"), 41 * 41 - 60);
}

TEST(HardInputs, InconsistentOrientationIsReported) {
  SurfaceSamples m = Patch();
  for (size_t i = 0; i < m.faces.size() / 2; ++i) std::swap(m.faces[i][1], m.faces[i][2]);  // flip one half
  const Outcome o = RunOn("flipped", Obj(m));
  EXPECT_TRUE(Warned(o, "not consistently oriented"));
  EXPECT_GT(o.status.at("ok"), 41 * 10);            // the half facing the approach is analysed
  EXPECT_GT(o.status.at("not_selected"), 41 * 10);  // the other half faces away
}

TEST(HardInputs, CollinearAndTooSmallClouds) {
  std::string line_cloud, tiny;
  for (int i = 0; i < 40; ++i) line_cloud += std::to_string(i) + " " + std::to_string(2 * i) + " 10\n";
  for (int i = 0; i < 8; ++i)
    tiny += std::to_string(i % 3) + " " + std::to_string(i / 3) + " " + std::to_string(i * i % 5) + "\n";
  for (const auto& [name, content] : {std::pair{"line", line_cloud}, std::pair{"tiny", tiny}}) {
    test::TempDir dir;
    test::WriteFile(dir.File(std::string(name) + ".xyz"), content);
    JobOptions job = DefaultAnalyzeJob();
    job.input = dir.File(std::string(name) + ".xyz");
    job.output_dir = dir.File("out");
    job.quiet = true;
    try {
      RunJob(job);
      ADD_FAILURE() << name << ": a cloud with no fittable point must be refused";
    } catch (const SurfcapError& e) {
      EXPECT_EQ(e.code(), kExitBadInput);
      EXPECT_NE(std::string(e.what()).find("no point could be fitted"), std::string::npos) << e.what();
    }
    EXPECT_EQ(test::CountEntries(dir.File("out")), 0);
  }
}

TEST(HardInputs, MetresGivenAsMillimetresIsWarned) {
  const Outcome o = RunOn("metres", Obj(Patch(), 1.0));  // the file is in metres, read as mm: 40 um across
  EXPECT_TRUE(Warned(o, "is the file in metres?"));
}

}  // namespace
}  // namespace surfcap
