#include "pipeline/robot_report.h"

#include <Eigen/SVD>
#include <sstream>
#include <stdexcept>

#include "geometry/surface_frame.h"
#include "kinematics/tool_pose.h"
#include "pipeline/text_format.h"

namespace surfcap {
namespace {

template <typename M>
std::string JsonMatrix(const M& m) {
  std::string s = "[";
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) s += std::string(i || j ? ", " : "") + JsonNumber(m(i, j));
  }
  return s + "]";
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

}  // namespace

std::string RobotReport(const RobotQuery& query, bool json) {
  const RobotModel& robot = query.robot;
  std::optional<SurfacePointInBase> point;
  Eigen::Isometry3d pose;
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
  Joints q;
  bool have_q = false;
  PointKinematics kin;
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
  const std::vector<IkSolution> solutions = InverseKinematics(robot, pose);
  if (!have_q && !query.joints && !solutions.empty() && !point) {
    q = solutions.front().q;  // report J at the first solution when only a pose was given
    have_q = true;
  }
  Matrix6d J = Matrix6d::Zero();
  Eigen::Matrix<double, 6, 1> sv = Eigen::Matrix<double, 6, 1>::Zero();
  if (have_q) {
    J = GeometricJacobian(robot, q);
    sv = Eigen::JacobiSVD<Matrix6d>(J).singularValues();
  }

  std::string out;
  if (json) {
    out = "{\"model\": " + JsonString(robot.name) +
          ", \"tcp_in_flange_m\": " + JsonMatrix(robot.flange_from_tcp.translation().transpose()) +
          ",\n \"tcp\": " + JsonMatrix(pose.matrix());
    if (have_q) {
      out += ",\n \"q\": " + JsonMatrix(q.transpose()) + ",\n \"jacobian\": " + JsonMatrix(J) +
             ",\n \"singular_values\": " + JsonMatrix(sv.transpose());
    }
    out += ",\n \"solutions\": [";
    for (size_t i = 0; i < solutions.size(); ++i) {
      out += std::string(i ? ",\n   " : "\n   ") +
             "{\"branch\": " + JsonString(BranchName(solutions[i].branch)) +
             ", \"q\": " + JsonMatrix(solutions[i].q.transpose()) +
             ", \"status\": " + JsonString(IkStatusName(solutions[i].status)) +
             ", \"position_error_m\": " + JsonNumber(solutions[i].position_error_m) + "}";
    }
    out += "]";
    if (point) {
      out += ",\n \"surface_point\": {\"status\": " + JsonString(PointStatusName(kin.status)) +
             ", \"branch\": " + (kin.branch >= 0 ? JsonString(BranchName(kin.branch)) : std::string("null")) +
             ", \"sigma_min_J\": " + JsonNumber(kin.sigma_min_J);
      if (kin.status == PointStatus::kOk) {
        const Capability& c = kin.capability;
        out += ",\n   \"jc\": " + JsonMatrix(kin.JC) +
               ",\n   \"ellipse\": {\"sigma1\": " + JsonNumber(kin.ellipse.sigma1) +
               ", \"sigma2\": " + JsonNumber(kin.ellipse.sigma2) +
               ", \"minor_m_s\": " + JsonNumber(kin.ellipse.minor_m_s()) +
               ", \"major_m_s\": " + JsonNumber(kin.ellipse.major_m_s()) +
               ", \"minor_axis\": " + JsonMatrix(kin.ellipse.minor_axis.transpose()) +
               ", \"major_axis\": " + JsonMatrix(kin.ellipse.major_axis.transpose()) +
               "},\n   \"capability\": {\"capability_m_s\": " + JsonNumber(c.capability_m_s) +
               ", \"feed_min_m_s\": " + JsonNumber(c.feed_min_m_s) +
               ", \"feed_max_m_s\": " + JsonNumber(c.feed_max_m_s) +
               ", \"feed_max_direction\": " + JsonMatrix(c.feed_max_direction.transpose()) + "}";
      }
      out += "}";
    }
    out += "}\n";
    return out;
  }
  std::ostringstream t;
  t.precision(9);
  t << "robot " << robot.name << ", TCP " << robot.flange_from_tcp.translation().transpose()
    << " m from the flange\n";
  t << "base_from_tcp (m):\n" << TextMatrix(pose.matrix(), "  ");
  if (have_q) {
    t << "q (rad): " << q.transpose() << "\n";
    t << "J (rows vx vy vz wx wy wz, base axes):\n" << TextMatrix(J, "  ");
    t << "singular values of J: " << sv.transpose() << "\n";
  }
  t << solutions.size() << " IK solutions:\n";
  for (const IkSolution& s : solutions) {
    t << "  " << BranchName(s.branch) << "  [" << s.q.transpose() << "]  " << IkStatusName(s.status) << "\n";
  }
  if (point) {
    t << "surface point: " << PointStatusName(kin.status);
    if (kin.branch >= 0)
      t << " on branch " << BranchName(kin.branch) << ", sigma_min(J) = " << kin.sigma_min_J;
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

}  // namespace surfcap
