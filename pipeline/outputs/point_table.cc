#include "pipeline/outputs/point_table.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "pipeline/io/text_format.h"

namespace surfcap {
namespace {

constexpr double kEmpty = NAN;  // AppendNumber writes nothing for it

using Cell = std::function<void(const PointRow&, std::string&)>;

TableColumn Real(std::string name, std::string unit, std::function<double(const PointRow&)> value) {
  return {std::move(name), std::move(unit),
          [value](const PointRow& r, std::string& out) { AppendNumber(out, value(r)); }};
}

// Three columns NAME_x, NAME_y, NAME_z (or NAMEx...: `separator`) of a vector, empty unless `shown`.
void Vector(std::vector<TableColumn>& c, const std::string& name, const std::string& suffix,
            const std::string& unit, std::function<Eigen::Vector3d(const PointRow&)> vector,
            std::function<bool(const PointRow&)> shown) {
  for (int k = 0; k < 3; ++k) {
    c.push_back(Real(name + "xyz"[k] + suffix, unit,
                     [=](const PointRow& r) { return shown(r) ? vector(r)[k] : kEmpty; }));
  }
}

// Columns NAME<i><j> of a matrix's entries, row by row, empty unless `shown`.
template <typename Matrix>
void Entries(std::vector<TableColumn>& c, const std::string& name, const std::string& suffix,
             const std::string& unit, int rows, int cols,
             std::function<const Matrix&(const PointRow&)> matrix,
             std::function<bool(const PointRow&)> shown) {
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      c.push_back(Real(name + std::to_string(i) + std::to_string(j) + suffix, unit,
                       [=](const PointRow& r) { return shown(r) ? matrix(r)(i, j) : kEmpty; }));
    }
  }
}

bool SurfaceOk(const PointRow& r) { return r.surface_ok; }
bool RobotOk(const PointRow& r) { return r.robot->status == PointStatus::kOk; }
bool HasJoints(const PointRow& r) { return r.robot->branch >= 0; }

const char* Status(const PointRow& r) {
  if (r.robot) return PointStatusName(r.robot->status);
  if (r.surface->status == SurfaceStatus::kOk) return "ok";
  return r.surface->status == SurfaceStatus::kNotSelected ? "not_selected" : "fit_failed";
}

void SurfaceColumns(std::vector<TableColumn>& c) {
  c.push_back({"vertex", "",
               [](const PointRow& r, std::string& out) { AppendNumber(out, static_cast<long>(r.vertex)); }});
  c.push_back({"status", "text", [](const PointRow& r, std::string& out) { out += Status(r); }});
  c.push_back({"surface_status", "text",
               [](const PointRow& r, std::string& out) { out += SurfaceStatusName(r.surface->status); }});
  const auto ok_or_empty = [](double (*get)(const SurfaceFrame&)) {
    return [get](const PointRow& r) { return r.surface_ok ? get(r.frame) : kEmpty; };
  };
  c.push_back(Real("k1", "1/m", ok_or_empty([](const SurfaceFrame& f) { return f.k1_per_m; })));
  c.push_back(Real("k2", "1/m", ok_or_empty([](const SurfaceFrame& f) { return f.k2_per_m; })));
  c.push_back(Real("H", "1/m", ok_or_empty([](const SurfaceFrame& f) { return f.mean_curvature_per_m; })));
  c.push_back(
      Real("K", "1/m^2", ok_or_empty([](const SurfaceFrame& f) { return f.gauss_curvature_per_m2; })));
  const auto always = [](const PointRow&) { return true; };
  Vector(
      c, "part_", "_m", "m", [](const PointRow& r) { return r.frame.position_m; }, always);
  Vector(
      c, "part_n", "", "", [](const PointRow& r) { return r.frame.normal; }, SurfaceOk);
  Vector(
      c, "part_d1", "", "", [](const PointRow& r) { return r.frame.d1; }, SurfaceOk);
  Vector(
      c, "part_d2", "", "", [](const PointRow& r) { return r.frame.d2; }, SurfaceOk);
  Vector(
      c, "r_u_", "", "", [](const PointRow& r) { return r.frame.r_u; }, SurfaceOk);
  Vector(
      c, "r_v_", "", "", [](const PointRow& r) { return r.frame.r_v; }, SurfaceOk);
  Vector(
      c, "r_uu_", "_per_m", "1/m", [](const PointRow& r) { return r.frame.r_uu; }, SurfaceOk);
  Vector(
      c, "r_uv_", "_per_m", "1/m", [](const PointRow& r) { return r.frame.r_uv; }, SurfaceOk);
  Vector(
      c, "r_vv_", "_per_m", "1/m", [](const PointRow& r) { return r.frame.r_vv; }, SurfaceOk);
  c.push_back(Real("E", "", ok_or_empty([](const SurfaceFrame& f) { return f.E; })));
  c.push_back(Real("F", "", ok_or_empty([](const SurfaceFrame& f) { return f.F; })));
  c.push_back(Real("G", "", ok_or_empty([](const SurfaceFrame& f) { return f.G; })));
  c.push_back(Real("L_per_m", "1/m", ok_or_empty([](const SurfaceFrame& f) { return f.L; })));
  c.push_back(Real("M_per_m", "1/m", ok_or_empty([](const SurfaceFrame& f) { return f.M; })));
  c.push_back(Real("N_per_m", "1/m", ok_or_empty([](const SurfaceFrame& f) { return f.N; })));
  using M2 = decltype(SurfaceFrame::weingarten);
  using M32 = decltype(SurfaceFrame::S_v);
  using M23 = decltype(SurfaceFrame::S_v_pinv);
  using M3 = decltype(SurfaceFrame::S_C);
  Entries<M2>(
      c, "W", "_per_m", "1/m", 2, 2, [](const PointRow& r) -> const M2& { return r.frame.weingarten; },
      SurfaceOk);
  Entries<M32>(
      c, "Sv", "", "", 3, 2, [](const PointRow& r) -> const M32& { return r.frame.S_v; }, SurfaceOk);
  Entries<M23>(
      c, "Svp", "", "", 2, 3, [](const PointRow& r) -> const M23& { return r.frame.S_v_pinv; }, SurfaceOk);
  Entries<M32>(
      c, "Sw", "_per_m", "1/m", 3, 2, [](const PointRow& r) -> const M32& { return r.frame.S_w; }, SurfaceOk);
  Entries<M3>(
      c, "SC", "_per_m", "1/m", 3, 3, [](const PointRow& r) -> const M3& { return r.frame.S_C; }, SurfaceOk);
  c.push_back(Real("fit_condition", "", [](const PointRow& r) { return r.surface->fit_condition; }));
  c.push_back(Real("pca_ratio", "", [](const PointRow& r) { return r.surface->pca_ratio; }));
  c.push_back({"neighbours", "", [](const PointRow& r, std::string& out) {
                 AppendNumber(out, static_cast<long>(r.surface->neighbour_count));
               }});
}

void RobotColumns(std::vector<TableColumn>& c, RobotStructure structure) {
  Vector(
      c, "p", "", "m", [](const PointRow& r) { return r.position_in_base_m; }, SurfaceOk);
  Vector(
      c, "n", "", "", [](const PointRow& r) { return r.normal_in_base; }, SurfaceOk);
  for (int i = 0; i < 6; ++i) {
    c.push_back(Real("q" + std::to_string(i + 1), "rad",
                     [i](const PointRow& r) { return HasJoints(r) ? r.robot->q[i] : kEmpty; }));
  }
  c.push_back(Real("tool_roll", "rad",
                   [](const PointRow& r) { return HasJoints(r) ? r.robot->tool_roll_rad : kEmpty; }));
  c.push_back({"branch", "text", [structure](const PointRow& r, std::string& out) {
                 if (HasJoints(r)) out += BranchName(r.robot->branch, structure);
               }});
  using M63 = decltype(PointKinematics::JC);
  Entries<M63>(
      c, "jc_", "", "rad/m", 6, 3, [](const PointRow& r) -> const M63& { return r.robot->JC; }, RobotOk);
  const auto ok_or_empty = [](double (*get)(const PointKinematics&)) {
    return [get](const PointRow& r) { return RobotOk(r) ? get(*r.robot) : kEmpty; };
  };
  c.push_back(
      Real("sigma1", "rad/m", ok_or_empty([](const PointKinematics& k) { return k.ellipse.sigma1; })));
  c.push_back(
      Real("sigma2", "rad/m", ok_or_empty([](const PointKinematics& k) { return k.ellipse.sigma2; })));
  Vector(
      c, "major_", "", "", [](const PointRow& r) { return r.robot->ellipse.major_axis; }, RobotOk);
  Vector(
      c, "minor_", "", "", [](const PointRow& r) { return r.robot->ellipse.minor_axis; }, RobotOk);
  c.push_back(Real("capability", "m/s per rad/s",
                   ok_or_empty([](const PointKinematics& k) { return k.capability.capability_m_s; })));
  c.push_back(Real("minor_m_s", "m/s per rad/s",
                   ok_or_empty([](const PointKinematics& k) { return k.capability.minor_m_s; })));
  c.push_back(Real("major_m_s", "m/s per rad/s",
                   ok_or_empty([](const PointKinematics& k) { return k.capability.major_m_s; })));
  c.push_back(Real("feed_min", "m/s",
                   ok_or_empty([](const PointKinematics& k) { return k.capability.feed_min_m_s; })));
  c.push_back(Real("feed_max", "m/s",
                   ok_or_empty([](const PointKinematics& k) { return k.capability.feed_max_m_s; })));
  Vector(
      c, "feed_max_", "", "", [](const PointRow& r) { return r.robot->capability.feed_max_direction; },
      RobotOk);
  c.push_back(Real("sigma_min_J", "", [](const PointRow& r) {
    return RobotOk(r) || HasJoints(r) ? r.robot->sigma_min_J : kEmpty;
  }));
}

}  // namespace

std::vector<TableColumn> PointTableColumns(bool with_robot, bool with_face, RobotStructure structure) {
  std::vector<TableColumn> c;
  SurfaceColumns(c);
  if (with_robot) RobotColumns(c, structure);
  if (with_face) {
    c.push_back({"face", "", [](const PointRow& r, std::string& out) {
                   AppendNumber(out, static_cast<long>(r.cad_face));
                 }});
  }
  return c;
}

double WritePointTable(OutputSet& files, const std::string& path, const SurfaceAnalysis& analysis,
                       const std::vector<int>& cad_face, const ParallelTouchVector<PointKinematics>* robot,
                       const Eigen::Isometry3d& base_from_part, RobotStructure structure) {
  const bool with_face = !cad_face.empty() && cad_face.size() == analysis.points.size();
  const std::vector<TableColumn> columns = PointTableColumns(robot != nullptr, with_face, structure);
  std::string header;
  for (const TableColumn& column : columns) header += (header.empty() ? "" : ",") + column.name;
  header += '\n';
  const int n = static_cast<int>(analysis.points.size());
  constexpr int kRowsPerBlock = 2048, kBlocksPerRound = 16;
  const int blocks = (n + kRowsPerBlock - 1) / kRowsPerBlock;
  const auto format_block = [&](int block, std::string& csv) {
    csv.reserve(static_cast<size_t>(kRowsPerBlock) * (robot ? 2200 : 1400));
    PointRow row;
    for (int v = block * kRowsPerBlock; v < std::min(n, (block + 1) * kRowsPerBlock); ++v) {
      row.vertex = v;
      if (with_face) row.cad_face = cad_face[v];
      row.surface = &analysis.points[v];
      row.surface_ok = row.surface->status == SurfaceStatus::kOk;
      row.frame = FullFrame(*row.surface);  // SurfacePoint keeps the Monge frame only
      if (robot) {
        row.robot = &(*robot)[v];
        row.position_in_base_m = base_from_part * row.frame.position_m;
        row.normal_in_base = base_from_part.linear() * row.frame.normal;
      }
      for (size_t i = 0; i < columns.size(); ++i) {
        if (i) csv += ',';
        columns[i].cell(row, csv);
      }
      csv += '\n';
    }
  };
  double mb = 0;
  std::vector<std::string> round;
  size_t in_round = 0;
  int next_block = -1;  // -1: the header first
  files.Add(path, [&]() -> const std::string* {
    if (next_block < 0) {
      next_block = 0;
      mb += header.size() / 1e6;
      return &header;
    }
    if (in_round == round.size()) {
      if (next_block >= blocks) return nullptr;
      round.assign(std::min(kBlocksPerRound, blocks - next_block), std::string());
      tbb::parallel_for(0, static_cast<int>(round.size()),
                        [&](int i) { format_block(next_block + i, round[i]); });
      next_block += static_cast<int>(round.size());
      in_round = 0;
    }
    mb += round[in_round].size() / 1e6;
    return &round[in_round++];
  });
  return mb;
}

}  // namespace surfcap
