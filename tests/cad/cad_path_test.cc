// A tool path on a CAD model lies on its exact faces, not on their tessellation: a raster over a STEP
// sphere (R 40 mm, tessellated within 15 um) has every point on the sphere, its tangent in the
// tangent plane and the tool (forward kinematics of the joints written) along the normal, each to the
// precision of the projection and the inverse kinematics.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include "../pipeline/test_files.h"
#include "kinematics/arms/forward_kinematics.h"
#include "kinematics/arms/robot_model.h"
#include "test_shapes.h"

namespace surfcap {
namespace {

// The rows of a CSV file as maps from its header's names to the cells.
std::vector<std::map<std::string, std::string>> CsvRows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> names;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    if (names.empty()) {
      names = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < names.size() && i < cells.size(); ++i) row[names[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(CadPath, RasterPointsLieOnTheExactFaces) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(test::Primitive::kSphere, dir.File("sphere.step")));
  const auto r = test::Run(std::string(SURFCAP_BINARY) + " path " + dir.File("sphere.step") +
                           " --raster 0 --step 10 --joint-accel 15 --program ros --no-table -q --no-report "
                           "--no-png -o " +
                           dir.File("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  const std::string yaml = test::ReadFile(dir.File("out/sphere_trajectory.yaml"));
  ASSERT_TRUE(std::regex_search(
      yaml, m,
      std::regex(R"(base_from_part: translation \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm, )"
                 R"(rotation vector \(0\.000000, 0\.000000, 0\.000000\))")))
      << yaml.substr(0, 600);
  const Eigen::Vector3d part_in_base_m(std::stod(m[1]) * 1e-3, std::stod(m[2]) * 1e-3,
                                       std::stod(m[3]) * 1e-3);
  const RobotModel ur5 = BuiltInRobot("ur5");
  std::vector<std::map<std::string, std::string>> rows;
  for (const auto& row : CsvRows(test::ReadFile(dir.File("out/sphere_path.csv")))) {
    if (row.at("status") == "ok") rows.push_back(row);
  }
  ASSERT_GT(rows.size(), 30u);
  // The sphere's centre in the base frame from the points themselves (|p|^2 = 2 p.c + R^2 - |c|^2, linear
  // least squares): the header gives the placement to 1 um only.
  Eigen::MatrixXd a(rows.size(), 4);
  Eigen::VectorXd b(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const Eigen::Vector3d p(std::stod(rows[i].at("px")), std::stod(rows[i].at("py")),
                            std::stod(rows[i].at("pz")));
    a.row(i) << 2 * p.x(), 2 * p.y(), 2 * p.z(), 1;
    b[i] = p.squaredNorm();
  }
  const Eigen::Vector4d fit = a.colPivHouseholderQr().solve(b);
  const Eigen::Vector3d centre = fit.head<3>();
  EXPECT_LT((centre - part_in_base_m).norm(), 1e-6);  // the sphere is centred at the part's origin
  double worst_radius_m = 0, worst_tangent = 0, worst_axis_rad = 0;
  const int ok = static_cast<int>(rows.size());
  for (const auto& row : rows) {
    const Eigen::Vector3d p =
        Eigen::Vector3d(std::stod(row.at("px")), std::stod(row.at("py")), std::stod(row.at("pz"))) - centre;
    const Eigen::Vector3d n = p.normalized();  // the sphere's outward normal
    const Eigen::Vector3d t(std::stod(row.at("tx")), std::stod(row.at("ty")), std::stod(row.at("tz")));
    Joints q;
    for (int j = 0; j < 6; ++j) q[j] = std::stod(row.at("q" + std::to_string(j + 1)));
    const Eigen::Vector3d tool_z = TcpPose(ur5, q).linear().col(2);
    worst_radius_m = std::max(worst_radius_m, std::abs(p.norm() - 0.04));
    worst_tangent = std::max(worst_tangent, std::abs(t.dot(n)));
    worst_axis_rad = std::max(worst_axis_rad, std::atan2(tool_z.cross(n).norm(), -tool_z.dot(n)));
  }
  std::printf(
      "%d points on the STEP sphere: radius off by %.2g m, tangent %.2g out of the tangent plane, tool "
      "axis %.2g rad off the normal\n",
      ok, worst_radius_m, worst_tangent, worst_axis_rad);
  // The path CSV's positions carry 1e-9 m (9 decimals), which bounds the first and, over the 40 mm
  // radius, the normal the other two are measured against (5e-10 / 0.04 = 1.25e-8 rad). From the
  // tessellation's jets instead (the blended surface alone): 0.28 mm and 0.12 rad at the worst.
  EXPECT_LT(worst_radius_m, 2e-9);
  EXPECT_LT(worst_tangent, 5e-8);
  EXPECT_LT(worst_axis_rad, 5e-8);
}

}  // namespace
}  // namespace surfcap
