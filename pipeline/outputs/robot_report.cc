#include "pipeline/outputs/robot_report.h"

#include <Eigen/SVD>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "geometry/surface/surface_frame.h"
#include "kinematics/method/tool_pose.h"
#include "pipeline/io/json_format.h"

namespace surfcap {
namespace {

using Json = nlohmann::ordered_json;

// A matrix's entries, row by row.
template <typename M>
Json JsonMatrix(const M& m) {
  Json a = Json::array();
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) a.push_back(m(i, j));
  }
  return a;
}

template <typename M>
std::string TextMatrix(const M& m, const std::string& indent) {
  std::ostringstream out;
  out.precision(9);
  for (int i = 0; i < m.rows(); ++i) {
    out << indent;
    for (int j = 0; j < m.cols(); ++j) {
      out.width(16);
      out << m(i, j);
    }
    out << "\n";
  }
  return out.str();
}

// Everything the report shows, computed.
struct Figures {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool have_q = false;
  Joints q = Joints::Zero();
  Matrix6d J = Matrix6d::Zero();
  Eigen::Matrix<double, 6, 1> sv = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<IkSolution> solutions;
  bool at_point = false;
  PointKinematics kin;
};

Figures Evaluate(const RobotQuery& query) {
  Figures fig;
  const RobotModel& robot = query.robot;
  std::optional<SurfacePointInBase> point;
  Eigen::Isometry3d& pose = fig.pose;
  if (query.surface) {
    const auto& s = query.surface.value();
    const Eigen::Vector3d n = s.normal.normalized();
    Eigen::Vector3d d1 = s.d1 - s.d1.dot(n) * n;
    if (!(d1.norm() > 1e-9)) throw std::invalid_argument("d1 must not be parallel to the normal");
    d1.normalize();
    const SurfaceFrame f = SurfaceFrameFromMonge(s.position_m, d1, n.cross(d1), n, s.k1_per_m, s.k2_per_m);
    point = SurfacePointInBase{f.position_m, f.normal, f.S_v, f.S_w};
    pose = ToolPoseAtSurfacePoint(f.position_m, f.normal, query.point.roll_reference_in_base);
  }
  Joints& q = fig.q;
  bool& have_q = fig.have_q;
  PointKinematics& kin = fig.kin;
  if (point) {
    kin = AnalyzeSurfacePoint(robot, *point, query.branch, query.point);
    if (kin.branch >= 0) {
      q = kin.q;
      have_q = true;
    }
  } else if (query.joints) {
    q = *query.joints;
    have_q = true;
    pose = TcpPose(robot, q);
  } else if (query.base_from_tcp) {
    pose = *query.base_from_tcp;
  } else {
    throw std::invalid_argument("give joints, a TCP pose or a surface point");
  }
  fig.solutions = InverseKinematics(robot, pose);
  const std::vector<IkSolution>& solutions = fig.solutions;
  if (!have_q && !query.joints && !solutions.empty() && !point) {
    q = solutions.front().q;  // report J at the first solution when only a pose was given
    have_q = true;
  }
  if (have_q) {
    fig.J = GeometricJacobian(robot, q);
    fig.sv = Eigen::JacobiSVD<Matrix6d>(fig.J).singularValues();
  }
  fig.at_point = point.has_value();
  return fig;
}

Json PointJson(const PointKinematics& kin, RobotStructure structure) {
  Json p = {{"status", PointStatusName(kin.status)},
            {"branch", kin.branch >= 0 ? Json(BranchName(kin.branch, structure)) : Json(nullptr)},
            {"sigma_min_J", kin.sigma_min_J}};
  if (kin.status == PointStatus::kOk) {
    const Capability& c = kin.capability;
    p["jc"] = JsonMatrix(kin.JC);
    p["ellipse"] = {{"sigma1", kin.ellipse.sigma1},
                    {"sigma2", kin.ellipse.sigma2},
                    {"minor_m_s", kin.ellipse.minor_m_s()},
                    {"major_m_s", kin.ellipse.major_m_s()},
                    {"minor_axis", JsonMatrix(kin.ellipse.minor_axis.transpose())},
                    {"major_axis", JsonMatrix(kin.ellipse.major_axis.transpose())}};
    p["capability"] = {{"capability_m_s", c.capability_m_s},
                       {"feed_min_m_s", c.feed_min_m_s},
                       {"feed_max_m_s", c.feed_max_m_s},
                       {"feed_max_direction", JsonMatrix(c.feed_max_direction.transpose())}};
  }
  return p;
}

std::string ReportJson(const RobotModel& robot, const Figures& fig) {
  Json j = {{"model", robot.name},
            {"structure", RobotStructureName(robot.structure)},
            {"tcp_in_flange_m", JsonMatrix(robot.flange_from_tcp.translation().transpose())},
            {"tcp", JsonMatrix(fig.pose.matrix())}};
  if (fig.have_q) {
    j["q"] = JsonMatrix(fig.q.transpose());
    j["jacobian"] = JsonMatrix(fig.J);
    j["singular_values"] = JsonMatrix(fig.sv.transpose());
  }
  Json solutions = Json::array();
  for (const IkSolution& s : fig.solutions) {
    solutions.push_back({{"branch", BranchName(s.branch, robot.structure)},
                         {"q", JsonMatrix(s.q.transpose())},
                         {"status", IkStatusName(s.status)},
                         {"position_error_m", s.position_error_m}});
  }
  j["solutions"] = solutions;
  if (fig.at_point) j["surface_point"] = PointJson(fig.kin, robot.structure);
  return PrettyJson(j);
}

// What kind of arm and IK: for an OPW arm its seven lengths, as read off a URDF or built in.
std::string StructureText(const RobotModel& robot) {
  std::ostringstream t;
  switch (robot.structure) {
    case RobotStructure::kUr:
      return "UR arm, closed-form IK";
    case RobotStructure::kGeneral:
      return "general 6R chain, numerical IK";
    case RobotStructure::kOpw: {
      const OpwGeometry& g = robot.opw;
      t << "OPW arm, closed-form IK; a1 " << g.a1_m << " a2 " << g.a2_m << " b " << g.b_m << " c1 " << g.c1_m
        << " c2 " << g.c2_m << " c3 " << g.c3_m << " c4 " << g.c4_m << " m";
      return t.str();
    }
  }
  return "";
}

std::string ReportText(const RobotModel& robot, const Figures& fig) {
  const Joints& q = fig.q;
  const PointKinematics& kin = fig.kin;
  std::ostringstream t;
  t.precision(9);
  t << "robot " << robot.name << " (" << StructureText(robot) << "), TCP "
    << robot.flange_from_tcp.translation().transpose() << " m from the flange\n";
  t << "base_from_tcp (m):\n" << TextMatrix(fig.pose.matrix(), "  ");
  if (fig.have_q) {
    t << "q (rad): " << q.transpose() << "\n";
    t << "J (rows vx vy vz wx wy wz, base axes):\n" << TextMatrix(fig.J, "  ");
    t << "singular values of J: " << fig.sv.transpose() << "\n";
  }
  t << fig.solutions.size() << " IK solutions:\n";
  for (const IkSolution& s : fig.solutions) {
    t << "  " << BranchName(s.branch, robot.structure) << "  [" << s.q.transpose() << "]  "
      << IkStatusName(s.status) << "\n";
  }
  if (fig.at_point) {
    t << "surface point: " << PointStatusName(kin.status);
    if (kin.branch >= 0)
      t << " on branch " << BranchName(kin.branch, robot.structure) << ", sigma_min(J) = " << kin.sigma_min_J;
    t << "\n";
    if (kin.status == PointStatus::kOk) {
      t << "J_C# (rad/m, rows joints, columns base x y z):\n" << TextMatrix(kin.JC, "  ");
      t << "ellipse semi-axes: minor " << kin.ellipse.minor_m_s() << " along ["
        << kin.ellipse.minor_axis.transpose() << "], major " << kin.ellipse.major_m_s() << " along ["
        << kin.ellipse.major_axis.transpose() << "] (m/s per rad/s)\n";
      t << "velocity capability " << kin.capability.capability_m_s
        << " m/s per rad/s; feed under joint limits: min " << kin.capability.feed_min_m_s << " m/s, max "
        << kin.capability.feed_max_m_s << " m/s along [" << kin.capability.feed_max_direction.transpose()
        << "]\n";
    }
  }
  return t.str();
}

}  // namespace

std::string RobotReport(const RobotQuery& query, bool json) {
  const Figures fig = Evaluate(query);
  return json ? ReportJson(query.robot, fig) : ReportText(query.robot, fig);
}

}  // namespace surfcap
