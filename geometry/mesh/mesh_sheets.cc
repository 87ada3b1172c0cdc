#include "geometry/mesh/mesh_sheets.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "geometry/surface/parallel_touch_allocator.h"

namespace surfcap {
namespace {

int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Angle of the triangle at corner c (0, 1, 2).
double CornerAngle(const SurfaceSamples& mesh, const std::array<int, 3>& f, int c) {
  const Eigen::Vector3d& p = mesh.positions_m[f[c]];
  const Eigen::Vector3d a = mesh.positions_m[f[(c + 1) % 3]] - p;
  const Eigen::Vector3d b = mesh.positions_m[f[(c + 2) % 3]] - p;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

struct EdgeCounts {
  int sharp = 0, non_manifold = 0, inconsistent = 0, smooth = 0, near_sharp = 0;
};

// Unit normals of the usable faces (distinct corners, non-zero finite area), zero for the others.
void FaceNormals(const SurfaceSamples& mesh, ParallelTouchVector<Eigen::Vector3d>& face_normals,
                 std::vector<char>& usable) {
  const int nf = static_cast<int>(mesh.faces.size());
  face_normals.resize(nf);
  usable.resize(nf);
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f != r.end(); ++f) {
      const auto& t = mesh.faces[f];
      const Eigen::Vector3d c = (mesh.positions_m[t[1]] - mesh.positions_m[t[0]])
                                    .cross(mesh.positions_m[t[2]] - mesh.positions_m[t[0]]);
      const double norm = c.norm();
      usable[f] = t[0] != t[1] && t[1] != t[2] && t[0] != t[2] && norm > 0 && std::isfinite(norm);
      face_normals[f] = usable[f] ? Eigen::Vector3d(c / norm) : Eigen::Vector3d::Zero();
    }
  });
}

// Vertex -> usable faces (CSR), each vertex's faces in increasing order.
void VertexFaces(const SurfaceSamples& mesh, const std::vector<char>& usable, MeshSheets& out) {
  const int nv = mesh.VertexCount(), nf = static_cast<int>(mesh.faces.size());
  out.vertex_face_offsets.assign(nv + 1, 0);
  for (int f = 0; f < nf; ++f) {
    if (!usable[f]) continue;
    for (int v : mesh.faces[f]) ++out.vertex_face_offsets[v + 1];
  }
  for (int v = 0; v < nv; ++v) out.vertex_face_offsets[v + 1] += out.vertex_face_offsets[v];
  out.vertex_faces.resize(out.vertex_face_offsets[nv]);
  {
    std::vector<int> fill(out.vertex_face_offsets.begin(), out.vertex_face_offsets.end() - 1);
    for (int f = 0; f < nf; ++f) {
      if (!usable[f]) continue;
      for (int v : mesh.faces[f]) out.vertex_faces[fill[v]++] = f;
    }
  }
}

// edge_kind of a face's corner c (the edge t[c] -> t[c+1], from the edge's first face): 0 otherwise.
constexpr char kSharpEdge = 1;      // two faces turning by more than the sharp-edge angle
constexpr char kNearSharpEdge = 2;  // two faces turning by kNearSharpShare of it to it

// The edges of usable face f that it is the first face of, classified: when edge t[c] -> t[c+1] is
// smooth and has exactly two faces, `across[3 f + c]` gets 1 + the other face, and the other face's
// slot for the edge gets 1 + f; edge_kind[3 f + c] marks sharp and near-sharp edges.
void ClassifyFaceEdges(const SurfaceSamples& mesh, const MeshSheets& out,
                       const ParallelTouchVector<Eigen::Vector3d>& face_normals, double cos_sharp,
                       double cos_near_sharp, int f, ParallelTouchVector<int>& across,
                       ParallelTouchVector<char>& edge_kind, EdgeCounts& n) {
  const auto& t = mesh.faces[f];
  for (int c = 0; c < 3; ++c) {
    const int a = t[c], b = t[(c + 1) % 3];
    const int* pa = out.vertex_faces.data() + out.vertex_face_offsets[a];
    const int* ea = out.vertex_faces.data() + out.vertex_face_offsets[a + 1];
    const int* pb = out.vertex_faces.data() + out.vertex_face_offsets[b];
    const int* eb = out.vertex_faces.data() + out.vertex_face_offsets[b + 1];
    int shared = 0, first = -1, other = -1;
    while (pa != ea && pb != eb) {  // both lists ascending
      if (*pa < *pb) {
        ++pa;
      } else if (*pb < *pa) {
        ++pb;
      } else {
        if (shared++ == 0) first = *pa;
        if (*pa != f) other = *pa;
        ++pa;
        ++pb;
      }
    }
    if (first != f) continue;  // classified from its first face
    if (shared == 2) {
      const auto& u = mesh.faces[other];
      bool same_direction = false;  // does `other` also run a -> b?
      int other_corner = 0;         // the edge's corner in `other`
      for (int k = 0; k < 3; ++k) {
        same_direction |= u[k] == a && u[(k + 1) % 3] == b;
        if ((u[k] == a || u[k] == b) && (u[(k + 1) % 3] == a || u[(k + 1) % 3] == b)) other_corner = k;
      }
      if (same_direction) ++n.inconsistent;
      const double cos = face_normals[f].dot(face_normals[other]);
      if (cos >= cos_sharp) {  // both faces' slots: no other face writes them (each edge has one first face)
        across[3 * size_t(f) + c] = other + 1;
        across[3 * size_t(other) + other_corner] = f + 1;
        ++n.smooth;
        n.near_sharp += cos < cos_near_sharp;
        if (cos < cos_near_sharp) edge_kind[3 * size_t(f) + c] = kNearSharpEdge;
      } else {
        ++n.sharp;
        edge_kind[3 * size_t(f) + c] = kSharpEdge;
      }
    } else if (shared > 2) {
      ++n.non_manifold;
    }
  }
}

// A near-sharp edge that continues a sharp one (sharing a vertex, its direction within
// kCreaseContinuationDeg of the sharp edge's) is sharp too, and so on along a chain: a crease whose
// facets turn by 25-32 deg round a small low-poly pad, or a chamfer's 40-deg edge whose last facets
// turn by 25, is one crease, not a crease broken by smooth edges where a fit would mix both sides
// (hysteresis, as in Canny's edge detector). A coarse smooth surface's near-sharp edges (a strip's
// rulings) meet sharp edges across, not along. Returns how many edges it made sharp.
constexpr double kCreaseContinuationDeg = 30;

int ContinueCreases(const SurfaceSamples& mesh, const ParallelTouchVector<char>& edge_kind,
                    ParallelTouchVector<int>& across) {
  const auto& p = mesh.positions_m;
  std::vector<std::pair<int, int>> crease_ends;  // (from, to): a crease arriving at vertex `to`
  std::vector<std::pair<int, size_t>> near_at;   // (vertex, slot 3 f + c) of each near-sharp edge's ends
  for (size_t slot = 0; slot < edge_kind.size(); ++slot) {
    if (!edge_kind[slot]) continue;
    const auto& t = mesh.faces[slot / 3];
    const int a = t[slot % 3], b = t[(slot % 3 + 1) % 3];
    if (edge_kind[slot] == kSharpEdge) {
      crease_ends.emplace_back(a, b);
      crease_ends.emplace_back(b, a);
    } else {
      near_at.emplace_back(a, slot);
      near_at.emplace_back(b, slot);
    }
  }
  std::sort(near_at.begin(), near_at.end());
  const double cos_continuation = std::cos(kCreaseContinuationDeg * M_PI / 180);
  int count = 0;
  while (!crease_ends.empty()) {  // each near-sharp edge made sharp carries the crease on
    const auto [from, to] = crease_ends.back();
    crease_ends.pop_back();
    const Eigen::Vector3d direction = (p[to] - p[from]).normalized();
    for (auto it = std::lower_bound(near_at.begin(), near_at.end(), std::pair{to, size_t(0)});
         it != near_at.end() && it->first == to; ++it) {
      const size_t slot = it->second;
      const int f = static_cast<int>(slot / 3), other = across[slot] - 1;
      if (other < 0) continue;  // made sharp already
      const auto& t = mesh.faces[f];
      const int a = t[slot % 3], b = t[(slot % 3 + 1) % 3], next = a == to ? b : a;
      if (!((p[next] - p[to]).normalized().dot(direction) >= cos_continuation)) continue;
      for (int k = 0; k < 3; ++k) {
        if (across[3 * size_t(other) + k] == f + 1) across[3 * size_t(other) + k] = 0;
      }
      across[slot] = 0;
      ++count;
      crease_ends.emplace_back(to, next);
    }
  }
  return count;
}

// The sheets: components of faces joined across smooth edges (the union order does not change
// them), numbered in order of first face: deterministic.
void NumberSheets(const std::vector<char>& usable, const ParallelTouchVector<int>& across, MeshSheets& out) {
  const int nf = static_cast<int>(usable.size());
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < across.size(); ++i) {
    const int f = static_cast<int>(i / 3), other = across[i] - 1;
    if (other > f) parent[FindRoot(parent, f)] = FindRoot(parent, other);  // each edge once
  }
  out.face_sheet.assign(nf, -1);
  std::vector<int> root_id(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (!usable[f]) continue;
    const int r = FindRoot(parent, f);
    if (root_id[r] < 0) root_id[r] = out.sheet_count++;
    out.face_sheet[f] = root_id[r];
  }
}

// The corner of face t at vertex v.
int CornerOf(const std::array<int, 3>& t, int v) { return t[0] == v ? 0 : (t[1] == v ? 1 : 2); }

// Whether an edge at v that joins no faces (`across` 0 from a face of v's fan) has another face of the
// fan too: a sharp edge (or a non-manifold one) through v or ending at it, not a boundary edge.
bool CreaseAt(const SurfaceSamples& mesh, const ParallelTouchVector<int>& across, const MeshSheets& out,
              int v) {
  const int first = out.vertex_face_offsets[v], count = out.vertex_face_offsets[v + 1] - first;
  for (int i = 0; i < count; ++i) {
    const int f = out.vertex_faces[first + i];
    const auto& t = mesh.faces[f];
    const int corner = CornerOf(t, v);
    for (const auto& [c, u] :
         {std::pair{corner, t[(corner + 1) % 3]}, std::pair{(corner + 2) % 3, t[(corner + 2) % 3]}}) {
      if (across[3 * size_t(f) + c] != 0) continue;
      for (int j = 0; j < count; ++j) {
        const auto& w = mesh.faces[out.vertex_faces[first + j]];
        if (j != i && (w[0] == u || w[1] == u || w[2] == u)) return true;
      }
    }
  }
  return false;
}

// The sectors of vertex v's fan: its faces (slots of vertex_faces) joined across the smooth edges at
// v (`across`); sector[i] is the root slot of slot offsets[v] + i. Returns CreaseAt(v).
bool FanSectors(const SurfaceSamples& mesh, const ParallelTouchVector<int>& across, const MeshSheets& out,
                int v, std::vector<int>& sector) {
  const int first = out.vertex_face_offsets[v], count = out.vertex_face_offsets[v + 1] - first;
  sector.assign(count, 0);
  // All on one sheet, and at most one edge at v not joined (seen from both its faces, or a boundary
  // edge from its one): the fan, a cycle or a chain of faces, is one sector (the common case).
  int unjoined = 0;
  bool one_sheet = true;
  for (int i = 0; i < count; ++i) {
    const int f = out.vertex_faces[first + i];
    const int corner = CornerOf(mesh.faces[f], v);
    unjoined += (across[3 * size_t(f) + corner] == 0) + (across[3 * size_t(f) + (corner + 2) % 3] == 0);
    one_sheet = one_sheet && out.face_sheet[f] == out.face_sheet[out.vertex_faces[first]];
  }
  if (unjoined == 0 && one_sheet) return false;
  const bool crease = CreaseAt(mesh, across, out, v);
  if (one_sheet && unjoined <= 2) return crease;
  std::iota(sector.begin(), sector.end(), 0);
  for (int i = 0; i < count; ++i) {
    const int f = out.vertex_faces[first + i];
    const int corner = CornerOf(mesh.faces[f], v);
    for (int c : {corner, (corner + 2) % 3}) {  // the edges v -> next and previous -> v
      const int g = across[3 * size_t(f) + c] - 1;
      if (g < f) continue;  // none, or joined from g's side
      for (int j = 0; j < count; ++j) {
        if (out.vertex_faces[first + j] == g) sector[FindRoot(sector, i)] = FindRoot(sector, j);
      }
    }
  }
  for (int i = 0; i < count; ++i) sector[i] = FindRoot(sector, i);
  return crease;
}

// Each vertex: the angle-weighted normal of each sector of its fan (faces joined across smooth edges
// at the vertex); keep the sector facing the approach most. A sector, not a sheet: a sheet may wrap
// round a sharp edge that fades out (a low-poly mesh's crease between a cylinder and its chamfer
// that turns smooth near a pad), and the faces across it must not blend into the vertex's normal.
void VertexSheets(const SurfaceSamples& mesh, const ParallelTouchVector<Eigen::Vector3d>& face_normals,
                  const ParallelTouchVector<int>& across, const Eigen::Vector3d& approach_direction,
                  MeshSheets& out) {
  const int nv = mesh.VertexCount();
  const Eigen::Vector3d approach = approach_direction.normalized();
  out.vertex_sheet.assign(nv, -1);
  out.vertex_normals.assign(nv, Eigen::Vector3d::Zero());
  out.vertex_face_in_sector.assign(out.vertex_faces.size(), 0);
  out.vertex_on_crease.assign(nv, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, nv, 1 << 12), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> sector;
    std::vector<std::pair<int, Eigen::Vector3d>> per_sector;  // sector's root slot, its normal sum
    for (int v = r.begin(); v != r.end(); ++v) {
      out.vertex_on_crease[v] = FanSectors(mesh, across, out, v, sector);
      per_sector.clear();
      const int first = out.vertex_face_offsets[v];
      for (int i = 0; i < static_cast<int>(sector.size()); ++i) {
        const auto& t = mesh.faces[out.vertex_faces[first + i]];
        const int corner = CornerOf(t, v);
        const Eigen::Vector3d weighted =
            CornerAngle(mesh, t, corner) * face_normals[out.vertex_faces[first + i]];
        auto it = std::find_if(per_sector.begin(), per_sector.end(),
                               [&](const auto& s) { return s.first == sector[i]; });
        if (it == per_sector.end()) {
          per_sector.emplace_back(sector[i], weighted);
        } else {
          it->second += weighted;
        }
      }
      double best = -2;
      int chosen = -1;
      for (const auto& [root, sum] : per_sector) {
        const double norm = sum.norm();
        if (!(norm > 0)) continue;
        const double facing = sum.dot(approach) / norm;
        if (facing > best) {
          best = facing;
          chosen = root;
          out.vertex_sheet[v] = out.face_sheet[out.vertex_faces[first + root]];
          out.vertex_normals[v] = sum / norm;
        }
      }
      for (int i = 0; i < static_cast<int>(sector.size()); ++i)
        out.vertex_face_in_sector[first + i] = chosen >= 0 && sector[i] == chosen;
    }
  });
}

}  // namespace

void MeshSheetsOptions::Check() const {
  if (!(sharp_edge_angle_deg > 0 && sharp_edge_angle_deg <= 180)) {
    throw std::invalid_argument("the sharp-edge angle must be in (0, 180] degrees");
  }
  if (!(approach.norm() > 0) || !approach.allFinite()) {
    throw std::invalid_argument("the approach direction must be a non-zero vector");
  }
}

MeshSheets ComputeMeshSheets(const SurfaceSamples& mesh, const MeshSheetsOptions& options) {
  options.Check();
  const int nf = static_cast<int>(mesh.faces.size());
  MeshSheets out;
  // The passes that do arithmetic run in parallel; the two counting sorts and the union of faces
  // into sheets stay serial (in serial order they need no atomics). The result does not depend on
  // the thread count.
  ParallelTouchVector<Eigen::Vector3d> face_normals;
  std::vector<char> usable;
  FaceNormals(mesh, face_normals, usable);
  VertexFaces(mesh, usable, out);
  // The faces of an edge a-b are the usable faces incident to both a and b (in a triangle any two
  // corners are joined by an edge). Each edge is classified once, from its first face; `across`
  // holds, for each face's corner c, 1 + the face joined to it across the edge t[c] -> t[c+1] when the
  // edge is smooth and has exactly two faces, else 0 (as the vector starts).
  const double cos_sharp = std::cos(options.sharp_edge_angle_deg * M_PI / 180.0);
  const double cos_near_sharp = std::cos(kNearSharpShare * options.sharp_edge_angle_deg * M_PI / 180.0);
  ParallelTouchVector<int> across(3 * static_cast<size_t>(nf));
  ParallelTouchVector<char> edge_kind(3 * static_cast<size_t>(nf));
  const EdgeCounts counts = tbb::parallel_reduce(
      tbb::blocked_range<int>(0, nf, 1 << 12), EdgeCounts{},
      [&](const tbb::blocked_range<int>& r, EdgeCounts n) {
        for (int f = r.begin(); f != r.end(); ++f) {
          if (usable[f]) {
            ClassifyFaceEdges(mesh, out, face_normals, cos_sharp, cos_near_sharp, f, across, edge_kind, n);
          }
        }
        return n;
      },
      [](EdgeCounts a, const EdgeCounts& b) {
        a.sharp += b.sharp;
        a.non_manifold += b.non_manifold;
        a.inconsistent += b.inconsistent;
        a.smooth += b.smooth;
        a.near_sharp += b.near_sharp;
        return a;
      });
  out.crease_continuation_count = counts.near_sharp > 0 ? ContinueCreases(mesh, edge_kind, across) : 0;
  out.sharp_edge_count = counts.sharp;
  out.smooth_edge_count = counts.smooth;
  out.near_sharp_edge_count = counts.near_sharp;
  out.non_manifold_edge_count = counts.non_manifold;
  out.inconsistent_edge_count = counts.inconsistent;

  NumberSheets(usable, across, out);
  VertexSheets(mesh, face_normals, across, options.approach, out);
  return out;
}

namespace {

// Whether face f may join the patch around a vertex with normal `normal`: it brings a new vertex
// (checked first: most visits do not) and faces within the allowed angle.
bool FaceJoinsPatch(const SurfaceSamples& mesh, const std::array<int, 3>& t, const Eigen::Vector3d& normal,
                    double min_normal_cos, const std::vector<unsigned>& stamp, unsigned mark) {
  if (stamp[t[0]] == mark && stamp[t[1]] == mark && stamp[t[2]] == mark) return false;
  if (min_normal_cos <= -1) return true;
  const Eigen::Vector3d c = (mesh.positions_m[t[1]] - mesh.positions_m[t[0]])
                                .cross(mesh.positions_m[t[2]] - mesh.positions_m[t[0]]);
  return c.dot(normal) >= min_normal_cos * c.norm();
}

}  // namespace

std::vector<int> MeshRingNeighbourhood(const SurfaceSamples& mesh, const MeshSheets& sheets, int vertex,
                                       int min_count, int max_count, double min_normal_cos,
                                       RingScratch& scratch) {
  const int nv = mesh.VertexCount();
  if (scratch.stamp.size() != static_cast<size_t>(nv)) {
    scratch.stamp.assign(nv, 0);
    scratch.current = 0;
  }
  if (++scratch.current == 0) {  // wrapped: clear
    std::fill(scratch.stamp.begin(), scratch.stamp.end(), 0);
    scratch.current = 1;
  }
  const unsigned mark = scratch.current;
  const int sheet = sheets.vertex_sheet[vertex];
  std::vector<int> result{vertex};
  if (sheet < 0) return result;
  const Eigen::Vector3d& normal = sheets.vertex_normals[vertex];
  scratch.stamp[vertex] = mark;
  scratch.ring.assign(1, vertex);
  while (static_cast<int>(result.size()) < min_count && !scratch.ring.empty()) {
    scratch.next.clear();
    for (int w : scratch.ring) {
      for (int k = sheets.vertex_face_offsets[w]; k < sheets.vertex_face_offsets[w + 1]; ++k) {
        const int f = sheets.vertex_faces[k];
        if (sheets.face_sheet[f] != sheet) continue;
        if (w == vertex && !sheets.vertex_face_in_sector[k]) continue;  // across a sharp edge at it
        if (!FaceJoinsPatch(mesh, mesh.faces[f], normal, min_normal_cos, scratch.stamp, mark)) continue;
        for (int u : mesh.faces[f]) {
          if (scratch.stamp[u] != mark) {
            scratch.stamp[u] = mark;
            scratch.next.push_back(u);
          }
        }
      }
    }
    // Sort the ring by index so that the result does not depend on face order of visits.
    std::sort(scratch.next.begin(), scratch.next.end());
    result.insert(result.end(), scratch.next.begin(), scratch.next.end());
    scratch.ring.swap(scratch.next);
  }
  if (static_cast<int>(result.size()) > max_count) {
    const Eigen::Vector3d& p = mesh.positions_m[vertex];
    std::stable_sort(result.begin() + 1, result.end(), [&](int a, int b) {
      return (mesh.positions_m[a] - p).squaredNorm() < (mesh.positions_m[b] - p).squaredNorm();
    });
    result.resize(max_count);
  }
  return result;
}

}  // namespace surfcap
