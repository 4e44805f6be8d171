// The JSON scene file (docs/scene-file.md): mesh files plus what OBJ lacks.

#include "scene_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::openmesh {
namespace {

using nlohmann::json;

constexpr size_t kMaxSceneFile = size_t(16) << 20;

// Reads one JSON object's fields, each named in its errors by its path in the file
// ("cameras[1].eye"), and refuses fields it does not know (a misspelt "fov" must not be
// silently ignored).
class Fields {
  public:
    Fields(const json& object, std::string where, std::set<std::string> known)
        : m_object(object), m_where(std::move(where)) {
        if (!object.is_object()) fail("", "must be an object");
        for (const auto& [key, value] : object.items())
            if (!known.count(key)) fail(key, "is not a field here (known: " + list(known) + ")");
    }
    bool has(const std::string& key) const { return m_object.contains(key); }
    const json& raw(const std::string& key) const { return m_object.at(key); }
    std::string path(const std::string& key) const {
        return m_where.empty() ? key : m_where + "." + key;
    }

    double number(const std::string& key, double fallback) const {
        if (!has(key)) return fallback;
        const json& v = raw(key);
        if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "must be a finite number");
        return v.get<double>();
    }
    int integer(const std::string& key, int fallback) const {
        if (!has(key)) return fallback;
        const json& v = raw(key);
        if (!v.is_number_integer()) fail(key, "must be a whole number");
        return v.get<int>();
    }
    std::string text(const std::string& key, const std::string& fallback = "") const {
        if (!has(key)) return fallback;
        if (!raw(key).is_string()) fail(key, "must be a string");
        return raw(key).get<std::string>();
    }
    std::string requiredText(const std::string& key) const {
        if (!has(key)) fail(key, "is missing");
        return text(key);
    }
    glm::dvec3 vec3(const std::string& key, const glm::dvec3& fallback) const {
        if (!has(key)) return fallback;
        const json& v = raw(key);
        if (!v.is_array() || v.size() != 3) fail(key, "must be three numbers [x, y, z]");
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i) {
            if (!v[size_t(i)].is_number() || !std::isfinite(v[size_t(i)].get<double>()))
                fail(key, "must be three finite numbers");
            out[i] = v[size_t(i)].get<double>();
        }
        return out;
    }
    Rgb rgb(const std::string& key, const Rgb& fallback) const {
        if (!has(key)) return fallback;
        const glm::dvec3 v = vec3(key, {});
        return {v.x, v.y, v.z};
    }
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        throw InputError((key.empty() ? (m_where.empty() ? "the file" : m_where) : path(key)) +
                         " " + problem);
    }

  private:
    static std::string list(const std::set<std::string>& s) {
        std::string out;
        for (const std::string& k : s) out += (out.empty() ? "" : ", ") + k;
        return out;
    }
    const json& m_object;
    std::string m_where;
};

std::string readText(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str().size() > kMaxSceneFile)
        throw InputError(path + ": larger than 16 MiB, not a scene file");
    return s.str();
}

// Adds `part` (one mesh file's scene) to `scene`: its objects appended, its materials merged by
// name (a name already present keeps the first file's values, with a warning when they differ).
void merge(Scene& scene, Scene part, const std::string& file, std::vector<std::string>& warnings) {
    std::vector<int> materialOf(part.materials.size());
    for (size_t i = 0; i < part.materials.size(); ++i) {
        const Material& m = part.materials[i];
        int found = -1;
        for (size_t j = 0; j < scene.materials.size(); ++j)
            if (scene.materials[j].name == m.name) found = int(j);
        if (found < 0) {
            Material copy = m;
            for (int* t : {&copy.kdTexture, &copy.ksTexture, &copy.gTexture, &copy.bumpTexture})
                if (*t != kNoTexture) *t += int(scene.textures.size());
            scene.materials.push_back(copy);
            found = int(scene.materials.size()) - 1;
        } else if (scene.materials[size_t(found)].kd.r != m.kd.r ||
                   scene.materials[size_t(found)].ks.r != m.ks.r ||
                   scene.materials[size_t(found)].g != m.g) {
            warnings.push_back(file + ": material '" + m.name +
                               "' differs from the one of that name read before; the first kept");
        }
        materialOf[i] = found;
    }
    const int objectBase = int(scene.objects.size());
    const unsigned vertexBase = unsigned(scene.mesh.positions.size());
    scene.objects.insert(scene.objects.end(), part.objects.begin(), part.objects.end());
    scene.textures.insert(scene.textures.end(), std::make_move_iterator(part.textures.begin()),
                          std::make_move_iterator(part.textures.end()));
    TriangleMesh& m = scene.mesh;
    const bool hadVertices = !m.positions.empty();
    // Normals and uvs stay only if every part has them.
    if (hadVertices && m.normals.size() != m.positions.size()) part.mesh.normals.clear();
    if (hadVertices && part.mesh.normals.empty()) m.normals.clear();
    if (hadVertices && m.uvs.size() != m.positions.size()) part.mesh.uvs.clear();
    if (hadVertices && part.mesh.uvs.empty()) m.uvs.clear();
    m.positions.insert(m.positions.end(), part.mesh.positions.begin(), part.mesh.positions.end());
    m.normals.insert(m.normals.end(), part.mesh.normals.begin(), part.mesh.normals.end());
    m.uvs.insert(m.uvs.end(), part.mesh.uvs.begin(), part.mesh.uvs.end());
    for (size_t t = 0; t < part.mesh.triangles.size(); ++t) {
        m.triangles.push_back(part.mesh.triangles[t] + glm::uvec3(vertexBase));
        m.objectIds.push_back(part.mesh.objectIds[t] + objectBase);
        m.materialIds.push_back(materialOf[size_t(part.mesh.materialIds[t])]);
    }
}

int materialNamed(const Scene& s, const std::string& name) {
    for (size_t i = 0; i < s.materials.size(); ++i)
        if (s.materials[i].name == name) return int(i);
    return -1;
}

void applyMaterial(Material& m, const Fields& f) {
    m.kd = f.rgb("kd", m.kd);
    m.ks = f.rgb("ks", m.ks);
    m.g = f.number("g", m.g);
    m.emission = f.rgb("emission", m.emission);
}

Camera camera(const Fields& f, int index) {
    Camera c;
    c.name = f.text("name", "camera " + std::to_string(index + 1));
    c.eye = f.vec3("eye", c.eye);
    c.target = f.vec3("target", c.target);
    c.up = f.vec3("up", c.up);
    c.verticalFovDegrees = f.number("fov_degrees", c.verticalFovDegrees);
    c.width = f.integer("width", c.width);
    c.height = f.integer("height", c.height);
    return c;
}

}  // namespace

LoadedScene readSceneFile(const std::string& path, const MeshReader& readMesh) {
    json doc;
    try {
        doc = json::parse(readText(path));
    } catch (const json::exception& e) {
        throw InputError(path + ": not JSON (" + e.what() + ")");
    }
    LoadedScene loaded;
    loaded.format = "json";
    Scene& scene = loaded.scene;
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    try {
        const Fields top(doc, "",
                         {"appear_scene", "meshes", "materials", "objects", "point_lights",
                          "environment", "cameras"});
        if (top.integer("appear_scene", 0) != 1)
            top.fail("appear_scene", "must be 1 (the scene file's version)");
        if (!top.has("meshes") || !top.raw("meshes").is_array() || top.raw("meshes").empty())
            top.fail("meshes", "must list at least one mesh file");
        for (size_t i = 0; i < top.raw("meshes").size(); ++i) {
            const Fields m(top.raw("meshes")[i], "meshes[" + std::to_string(i) + "]", {"file"});
            const std::string file = (folder / m.requiredText("file")).lexically_normal().string();
            LoadedScene part = readMesh(file);
            for (std::string& w : part.warnings) loaded.warnings.push_back(file + ": " + w);
            merge(scene, std::move(part.scene), file, loaded.warnings);
        }
        if (top.has("materials")) {
            if (!top.raw("materials").is_object())
                top.fail("materials", "must be an object keyed by material name");
            for (const auto& [name, value] : top.raw("materials").items()) {
                const Fields f(value, "materials." + name, {"kd", "ks", "g", "emission"});
                int i = materialNamed(scene, name);
                if (i < 0) {  // a new material, for "objects" to assign
                    Material m;
                    m.name = name;
                    scene.materials.push_back(m);
                    i = int(scene.materials.size()) - 1;
                }
                applyMaterial(scene.materials[size_t(i)], f);
            }
        }
        if (top.has("objects")) {
            if (!top.raw("objects").is_object())
                top.fail("objects", "must be an object keyed by object name");
            for (const auto& [name, value] : top.raw("objects").items()) {
                const Fields f(value, "objects." + name, {"material"});
                int object = -1;
                for (size_t i = 0; i < scene.objects.size(); ++i)
                    if (scene.objects[i].name == name) object = int(i);
                if (object < 0) f.fail("", "names no object of the meshes");
                const std::string material = f.requiredText("material");
                const int m = materialNamed(scene, material);
                if (m < 0)
                    f.fail("material",
                           "'" + material + "' is no material of the meshes or of \"materials\"");
                for (size_t t = 0; t < scene.mesh.triangleCount(); ++t)
                    if (scene.mesh.objectIds[t] == object) scene.mesh.materialIds[t] = m;
            }
        }
        if (top.has("point_lights")) {
            if (!top.raw("point_lights").is_array()) top.fail("point_lights", "must be a list");
            for (size_t i = 0; i < top.raw("point_lights").size(); ++i) {
                const Fields f(top.raw("point_lights")[i],
                               "point_lights[" + std::to_string(i) + "]",
                               {"name", "position", "intensity"});
                if (!f.has("position") || !f.has("intensity"))
                    f.fail("", "needs \"position\" and \"intensity\" (W/sr per channel)");
                scene.pointLights.push_back({f.text("name", "light " + std::to_string(i + 1)),
                                             f.vec3("position", {}), f.rgb("intensity", {})});
            }
        }
        if (top.has("environment")) {
            const Fields f(top.raw("environment"), "environment",
                           {"file", "scale", "rotation_degrees"});
            const std::string file = (folder / f.requiredText("file")).lexically_normal().string();
            oiio::ReadOptions read;
            read.encoding = oiio::ColorEncoding::Linear;
            EnvironmentLight e;
            e.name = file;
            e.radiance = oiio::readImage(file, read).image;
            e.scale = f.number("scale", 1.0);
            e.rotationDegrees = f.number("rotation_degrees", 0.0);
            if (const NegativeRadiance n = clampNegativeRadiance(e.radiance); n.values > 0)
                loaded.warnings.push_back("environment " + file + ": " + std::to_string(n.values) +
                                          " negative values (down to " +
                                          std::to_string(n.mostNegative) +
                                          ", the ringing of a filtered HDR) set to 0");
            scene.environment = std::move(e);
        }
        if (top.has("cameras")) {
            if (!top.raw("cameras").is_array()) top.fail("cameras", "must be a list");
            for (size_t i = 0; i < top.raw("cameras").size(); ++i)
                scene.cameras.push_back(camera(
                    Fields(top.raw("cameras")[i], "cameras[" + std::to_string(i) + "]",
                           {"name", "eye", "target", "up", "fov_degrees", "width", "height"}),
                    int(i)));
        }
    } catch (const InputError& e) {
        const std::string m = e.what();
        throw InputError(m.rfind(path, 0) == 0 ? m : path + ": " + m);
    }
    return loaded;
}

}  // namespace appear::openmesh
