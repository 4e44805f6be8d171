// PLY, OFF and STL through OpenMesh into core's Scene.

#include "openmesh_reader.h"

#include <filesystem>

// MeshIO before the kernel headers, as OpenMesh requires.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <appear/util/error.h>

#include "vertex_table.h"

namespace appear::openmesh {
namespace {

struct Traits : OpenMesh::DefaultTraits {
    VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::TexCoord2D);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

}  // namespace

LoadedScene readOpenMesh(const std::string& path, const std::string& format) {
    Mesh mesh;
    OpenMesh::IO::Options options =
        OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
    // OpenMesh prints its own complaints to std::cerr and reports only failure.
    if (!OpenMesh::IO::read_mesh(mesh, path, options))
        throw InputError(path + ": cannot be read as " + format +
                         " (missing, unreadable, or not a " + format + " file)");
    LoadedScene loaded;
    loaded.format = format;
    Scene& scene = loaded.scene;
    scene.objects.push_back({std::filesystem::path(path).stem().string()});
    Material m;
    m.name = "default";
    scene.materials.push_back(m);
    const bool normals = options.check(OpenMesh::IO::Options::VertexNormal);
    const bool uvs = options.check(OpenMesh::IO::Options::VertexTexCoord);
    VertexTable vertices(scene.mesh, normals, uvs);
    for (const auto& face : mesh.faces()) {
        glm::uvec3 triangle;
        int k = 0;
        for (const auto& v : face.vertices()) {
            if (k == 3) break;  // a TriMesh's faces are triangles
            const auto& p = mesh.point(v);
            const auto& n = mesh.normal(v);
            const auto& t = mesh.texcoord2D(v);
            triangle[k++] = vertices.add({v.idx(), v.idx(), v.idx()}, p.data(), n.data(), t.data());
        }
        scene.mesh.triangles.push_back(triangle);
        scene.mesh.objectIds.push_back(0);
        scene.mesh.materialIds.push_back(0);
    }
    return loaded;
}

}  // namespace appear::openmesh
