// The PCL reader module (reader_modules.h): the only translation unit that includes PCL.
#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "pipeline/io/errors.h"
#include "pipeline/io/reader_modules.h"

namespace surfcap {
namespace {

SurfaceSamples ReadWithPcl(const std::string& path, const InputInfo& info, double metres_per_unit) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int rc;
  if (info.format == InputFormat::kPcd) {
    pcl::PCDReader reader;
    rc = reader.read(path, blob, origin, orientation, version);
  } else {
    pcl::PLYReader reader;
    rc = reader.read(path, blob, origin, orientation, version);
  }
  if (rc < 0) throw InputError(path, "cannot parse the point cloud");
  // PCL's conversion indexes element 0 of an empty cloud (undefined behaviour, found by fuzzing).
  if (blob.width == 0 || blob.height == 0 || blob.data.empty() ||
      blob.data.size() < static_cast<size_t>(blob.width) * blob.height * blob.point_step) {
    throw InputError(path, "no points");
  }
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(blob, xyz);
  SurfaceSamples s;
  s.positions_m.reserve(xyz.size());
  for (const auto& p : xyz.points) s.positions_m.push_back(Eigen::Vector3d(p.x, p.y, p.z) * metres_per_unit);
  bool has_normals = false;
  for (const auto& f : blob.fields) has_normals = has_normals || f.name == "normal_x" || f.name == "nx";
  if (has_normals) {
    pcl::PointCloud<pcl::Normal> normals;
    pcl::fromPCLPointCloud2(blob, normals);
    if (normals.size() == xyz.size()) {
      for (const auto& n : normals.points) s.normals.emplace_back(n.normal_x, n.normal_y, n.normal_z);
    }
  }
  return s;
}

}  // namespace
}  // namespace surfcap

// The module's entry point (reader_modules.h).
extern "C" int surfcap_read_surface(const std::string& path,
                                    const std::string& /*data: PCL reads the file itself*/,
                                    const surfcap::InputInfo& info, double metres_per_unit,
                                    surfcap::SurfaceSamples& out, std::string& error) {
  return surfcap::CallReader([&] { return surfcap::ReadWithPcl(path, info, metres_per_unit); }, out, error);
}
