// OBJ + MTL through tinyobjloader (Debian's libtinyobjloader-dev) into core's Scene.

#include "obj_reader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

#include <tiny_obj_loader.h>

#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "vertex_table.h"

namespace appear::openmesh {
namespace {

// The textures the MTL names, each read once (by its path).
class TextureTable {
  public:
    TextureTable(Scene& scene, std::string folder) : m_scene(scene), m_folder(std::move(folder)) {}

    // The texture's index, kNoTexture for an empty name. Colour maps stored as integers are
    // sRGB-encoded (OIIO's Auto policy); scalar maps (exponent, bump) are linear data.
    int add(const std::string& name, bool colour, const std::string& material) {
        if (name.empty()) return kNoTexture;
        const std::string path = resolve(name);
        const auto key = std::make_pair(path, colour);
        if (auto it = m_index.find(key); it != m_index.end()) return it->second;
        oiio::ReadOptions read;
        read.encoding = colour ? oiio::ColorEncoding::Auto : oiio::ColorEncoding::Linear;
        oiio::LoadedImage image;
        try {
            image = oiio::readImage(path, read);
        } catch (const InputError& e) {
            throw InputError("material '" + material + "': texture " + name + ": " + e.what());
        }
        m_scene.textures.push_back({path, std::move(image.image)});
        const int index = int(m_scene.textures.size()) - 1;
        m_index[key] = index;
        return index;
    }

  private:
    // The MTL's folder joined with the name; a name written on Windows (".\\wood.jpg",
    // "maps\\wood.jpg", as many exporters do) that names no file here is tried with '/'.
    std::string resolve(const std::string& name) const {
        const auto inFolder = [&](const std::string& n) {
            return (std::filesystem::path(m_folder) / n).lexically_normal().string();
        };
        const std::string path = inFolder(name);
        std::error_code ec;
        if (name.find('\\') == std::string::npos || std::filesystem::exists(path, ec)) return path;
        std::string slashed = name;
        std::replace(slashed.begin(), slashed.end(), '\\', '/');
        return std::filesystem::exists(inFolder(slashed), ec) ? inFolder(slashed) : path;
    }

    Scene& m_scene;
    std::string m_folder;
    std::map<std::pair<std::string, bool>, int> m_index;
};

Rgb rgb(const tinyobj::real_t v[3]) {
    return {double(v[0]), double(v[1]), double(v[2])};
}

Material material(const tinyobj::material_t& m, TextureTable& textures,
                  std::vector<std::string>& warnings) {
    Material out;
    out.name = m.name;
    out.kd = rgb(m.diffuse), out.ks = rgb(m.specular), out.emission = rgb(m.emission);
    out.g = double(m.shininess);
    if (!(out.g >= 0 && out.g <= kMaxPhongExponent)) {
        const double clamped =
            std::clamp(std::isfinite(out.g) ? out.g : 0.0, 0.0, kMaxPhongExponent);
        warnings.push_back("material '" + m.name + "': Ns " + std::to_string(out.g) +
                           " clamped to " + std::to_string(clamped) +
                           " (the Phong exponent's range is [0, 10000])");
        out.g = clamped;
    }
    out.kdTexture = textures.add(m.diffuse_texname, true, m.name);
    out.ksTexture = textures.add(m.specular_texname, true, m.name);
    out.gTexture = textures.add(m.specular_highlight_texname, false, m.name);
    out.bumpTexture = textures.add(m.bump_texname, false, m.name);
    out.bumpScale = double(m.bump_texopt.bump_multiplier);
    return out;
}

void requireIndex(const std::string& path, const std::string& shape, int index, size_t count,
                  const char* what) {
    if (index < 0 || size_t(index) >= count)
        throw InputError(path + ": object '" + shape + "': a face refers to " + what + " " +
                         std::to_string(index + 1) + " of " + std::to_string(count));
}

}  // namespace

LoadedScene readObj(const std::string& path) {
    LoadedScene loaded;
    loaded.format = "obj";
    Scene& scene = loaded.scene;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config))
        throw InputError(path + ": " +
                         (reader.Error().empty() ? "cannot be read as OBJ" : reader.Error()));
    // A material library that is not found would silently leave every face grey.
    const std::string& warning = reader.Warning();
    if (warning.find("Material file") != std::string::npos ||
        warning.find("not found in .mtl") != std::string::npos)
        throw InputError(path + ": " + warning.substr(0, warning.find('\n')));

    const std::string folder = std::filesystem::path(path).parent_path().string();
    TextureTable textures(scene, folder);
    try {
        for (const tinyobj::material_t& m : reader.GetMaterials())
            scene.materials.push_back(material(m, textures, loaded.warnings));
    } catch (const InputError& e) {
        throw InputError(path + ": " + e.what());
    }
    int defaultMaterial = -1;  // "default", added for faces without usemtl

    const tinyobj::attrib_t& a = reader.GetAttrib();
    const auto& shapes = reader.GetShapes();
    size_t corners = 0, withNormal = 0, withUv = 0;
    for (const auto& shape : shapes)
        for (const tinyobj::index_t& i : shape.mesh.indices) {
            ++corners;
            withNormal += i.normal_index >= 0, withUv += i.texcoord_index >= 0;
        }
    const bool normals = corners > 0 && withNormal == corners;
    const bool uvs = corners > 0 && withUv == corners;
    if (withNormal > 0 && !normals)
        loaded.warnings.push_back("normals on " + std::to_string(withNormal) + " of " +
                                  std::to_string(corners) + " corners: dropped, flat shading");
    if (withUv > 0 && !uvs)
        loaded.warnings.push_back("texture coordinates on " + std::to_string(withUv) + " of " +
                                  std::to_string(corners) +
                                  " corners: dropped, textures not applied");

    VertexTable vertices(scene.mesh, normals, uvs);
    for (const auto& shape : shapes) {
        if (shape.mesh.indices.empty()) continue;
        scene.objects.push_back({shape.name.empty()
                                     ? "object " + std::to_string(scene.objects.size() + 1)
                                     : shape.name});
        const int object = int(scene.objects.size()) - 1;
        for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            int m = shape.mesh.material_ids[f];
            if (m < 0) {
                if (defaultMaterial < 0) {
                    Material d;
                    d.name = "default";
                    scene.materials.push_back(d);
                    defaultMaterial = int(scene.materials.size()) - 1;
                }
                m = defaultMaterial;
            }
            glm::uvec3 triangle;
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& i = shape.mesh.indices[3 * f + size_t(k)];
                requireIndex(path, shape.name, i.vertex_index, a.vertices.size() / 3, "vertex");
                if (normals)
                    requireIndex(path, shape.name, i.normal_index, a.normals.size() / 3, "normal");
                if (uvs)
                    requireIndex(path, shape.name, i.texcoord_index, a.texcoords.size() / 2,
                                 "texture coordinate");
                const float* p = &a.vertices[3 * size_t(i.vertex_index)];
                const float* n = normals ? &a.normals[3 * size_t(i.normal_index)] : nullptr;
                const float* t = uvs ? &a.texcoords[2 * size_t(i.texcoord_index)] : nullptr;
                triangle[k] =
                    vertices.add({i.vertex_index, i.normal_index, i.texcoord_index}, p, n, t);
            }
            scene.mesh.triangles.push_back(triangle);
            scene.mesh.objectIds.push_back(object);
            scene.mesh.materialIds.push_back(m);
        }
    }
    return loaded;
}

}  // namespace appear::openmesh
