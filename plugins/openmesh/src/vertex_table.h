#pragma once

// Builds a TriangleMesh's shared vertices from a file's corners: one vertex per distinct
// (position, normal, texture coordinate) index triple, as the file numbers them.

#include <array>
#include <map>

#include <appear/scene/scene.h>

namespace appear::openmesh {

class VertexTable {
  public:
    // keepNormals / keepUvs: whether the mesh gets normals and texture coordinates at all.
    VertexTable(TriangleMesh& mesh, bool keepNormals, bool keepUvs)
        : m_mesh(mesh), m_normals(keepNormals), m_uvs(keepUvs) {}

    // The vertex for a corner: its file indices (-1: none) and the values they name (null where
    // not kept).
    unsigned add(const std::array<int, 3>& key, const float* position, const float* normal,
                 const float* uv) {
        const std::array<int, 3> k = {key[0], m_normals ? key[1] : -1, m_uvs ? key[2] : -1};
        if (auto it = m_index.find(k); it != m_index.end()) return it->second;
        m_mesh.positions.emplace_back(position[0], position[1], position[2]);
        if (m_normals) m_mesh.normals.emplace_back(normal[0], normal[1], normal[2]);
        if (m_uvs) m_mesh.uvs.emplace_back(uv[0], uv[1]);
        const unsigned index = unsigned(m_mesh.positions.size() - 1);
        m_index.emplace(k, index);
        return index;
    }

  private:
    TriangleMesh& m_mesh;
    bool m_normals, m_uvs;
    std::map<std::array<int, 3>, unsigned> m_index;
};

}  // namespace appear::openmesh
