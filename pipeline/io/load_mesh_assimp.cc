// The assimp reader module (reader_modules.h): the only translation unit that includes assimp.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "pipeline/io/errors.h"
#include "pipeline/io/reader_modules.h"

namespace surfcap {
namespace {

SurfaceSamples ReadWithAssimp(const std::string& path, const std::string& data, const InputInfo& info,
                              double metres_per_unit) {
  Assimp::Importer importer;
  // STL is a triangle soup: JoinIdenticalVertices welds it only together with DropNormals
  // (assimp 5.2.5: with the facet normals kept, every corner stays its own vertex).
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags =
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_DropNormals | aiProcess_SortByPType;
  const char* hint = "stl";
  switch (info.format) {
    case InputFormat::kPly:
      hint = "ply";
      break;
    case InputFormat::kObj:
      hint = "obj";
      break;
    case InputFormat::kOff:
      hint = "off";
      break;
    default:
      break;
  }
  const aiScene* scene = importer.ReadFileFromMemory(data.data(), data.size(), flags, hint);
  if (!scene || !scene->mRootNode) {
    throw InputError(path, std::string("cannot parse: ") + importer.GetErrorString());
  }
  SurfaceSamples s;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int offset = static_cast<int>(s.positions_m.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      s.positions_m.push_back(Eigen::Vector3d(p.x, p.y, p.z) * metres_per_unit);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && face.mIndices[c] < mesh->mNumVertices;
      if (!ok) throw InputError(path, "a face refers to a vertex that does not exist");
      s.faces.push_back({offset + static_cast<int>(face.mIndices[0]),
                         offset + static_cast<int>(face.mIndices[1]),
                         offset + static_cast<int>(face.mIndices[2])});
    }
  }
  if (s.faces.empty()) throw InputError(path, "no triangles");
  return s;
}

}  // namespace
}  // namespace surfcap

// The module's entry point (reader_modules.h).
extern "C" int surfcap_read_surface(const std::string& path, const std::string& data,
                                    const surfcap::InputInfo& info, double metres_per_unit,
                                    surfcap::SurfaceSamples& out, std::string& error) {
  return surfcap::CallReader([&] { return surfcap::ReadWithAssimp(path, data, info, metres_per_unit); }, out,
                             error);
}
