// core's Scene -> OBJ + MTL + textures + a scene file for what OBJ lacks (issue 17, point 2).
// Deterministic text (every number as the shortest decimal that reads back as the same float, the
// precision OBJ readers keep; no dates), so the same scene gives the same bytes, an export of an
// export is byte-identical, and the files diff cleanly between edits.

#include <appear/openmesh/scene_io.h>

#include <cctype>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::openmesh {
namespace {

namespace fs = std::filesystem;

std::string number(double v) {
    return fmt::format("{}", float(v));
}

std::string triple(const Rgb& c) {
    return number(c.r) + " " + number(c.g) + " " + number(c.b);
}

// OBJ and MTL names end at white space: a name with spaces is written with underscores (and
// said so), an empty one gets a placeholder.
std::string objName(const std::string& name, const std::string& fallback,
                    std::vector<std::string>& warnings) {
    if (name.empty()) return fallback;
    std::string out = name;
    for (char& c : out)
        if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    if (out != name)
        warnings.push_back("'" + name + "' is written as '" + out + "' (OBJ names have no spaces)");
    return out;
}

// Files written so far, removed again unless the whole export completes.
class ExportFiles {
  public:
    ~ExportFiles() {
        if (m_done) return;
        std::error_code ec;
        for (const std::string& p : m_written) fs::remove(p, ec);
    }
    void write(const std::string& path, const std::function<void(const std::string&)>& write) {
        write(path);
        m_written.push_back(path);
    }
    void done() { m_done = true; }

  private:
    std::vector<std::string> m_written;
    bool m_done = false;
};

std::string mtlText(const Scene& scene, const std::vector<std::string>& names,
                    const std::vector<std::string>& textureFiles) {
    std::string t = "# appear scene export: materials in the normalised Phong model\n";
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        t += "\nnewmtl " + names[i] + "\n";
        t += "Kd " + triple(m.kd) + "\nKs " + triple(m.ks) + "\nNs " + number(m.g) + "\n";
        if (m.emits()) t += "Ke " + triple(m.emission) + "\n";
        t += "illum 2\n";
        const auto map = [&](const char* key, int texture, const std::string& options = "") {
            if (texture != kNoTexture)
                t += std::string(key) + " " + options + textureFiles[size_t(texture)] + "\n";
        };
        map("map_Kd", m.kdTexture);
        map("map_Ks", m.ksTexture);
        map("map_Ns", m.gTexture);
        map("bump", m.bumpTexture, "-bm " + number(m.bumpScale) + " ");
    }
    return t;
}

std::string objText(const Scene& scene, const std::string& mtlFile,
                    const std::vector<std::string>& objectNames,
                    const std::vector<std::string>& materialNames) {
    const TriangleMesh& m = scene.mesh;
    std::string t = "# appear scene export\nmtllib " + mtlFile + "\n";
    for (const glm::vec3& p : m.positions)
        t += "v " + number(p.x) + " " + number(p.y) + " " + number(p.z) + "\n";
    for (const glm::vec2& uv : m.uvs) t += "vt " + number(uv.x) + " " + number(uv.y) + "\n";
    for (const glm::vec3& n : m.normals)
        t += "vn " + number(n.x) + " " + number(n.y) + " " + number(n.z) + "\n";
    const bool uvs = !m.uvs.empty(), normals = !m.normals.empty();
    const auto corner = [&](uint32_t v) {
        const std::string i = std::to_string(v + 1);
        if (uvs && normals) return i + "/" + i + "/" + i;
        if (uvs) return i + "/" + i;
        if (normals) return i + "//" + i;
        return i;
    };
    // Objects in order, each its triangles in order; usemtl where the material changes.
    std::vector<std::vector<size_t>> byObject(scene.objects.size());
    for (size_t i = 0; i < m.triangles.size(); ++i) byObject[size_t(m.objectIds[i])].push_back(i);
    for (size_t o = 0; o < byObject.size(); ++o) {
        if (byObject[o].empty()) continue;
        t += "o " + objectNames[o] + "\n";
        int current = -1;
        for (size_t i : byObject[o]) {
            if (m.materialIds[i] != current) {
                current = m.materialIds[i];
                t += "usemtl " + materialNames[size_t(current)] + "\n";
            }
            const glm::uvec3& f = m.triangles[i];
            t += "f " + corner(f[0]) + " " + corner(f[1]) + " " + corner(f[2]) + "\n";
        }
    }
    return t;
}

// The scene file for what OBJ lacks: the mesh, point lights, the environment, cameras.
std::string sceneFileText(const Scene& scene, const std::string& objFile,
                          const std::string& environmentFile) {
    nlohmann::ordered_json j;
    j["appear_scene"] = 1;
    j["meshes"] = nlohmann::ordered_json::array({{{"file", objFile}}});
    if (!scene.pointLights.empty()) {
        auto& lights = j["point_lights"] = nlohmann::ordered_json::array();
        for (const PointLight& l : scene.pointLights)
            lights.push_back({{"name", l.name},
                              {"position", {l.position.x, l.position.y, l.position.z}},
                              {"intensity", {l.intensity.r, l.intensity.g, l.intensity.b}}});
    }
    if (scene.environment)
        j["environment"] = {{"file", environmentFile},
                            {"scale", scene.environment->scale},
                            {"rotation_degrees", scene.environment->rotationDegrees}};
    if (!scene.cameras.empty()) {
        auto& cameras = j["cameras"] = nlohmann::ordered_json::array();
        for (const Camera& c : scene.cameras)
            cameras.push_back({{"name", c.name},
                               {"eye", {c.eye.x, c.eye.y, c.eye.z}},
                               {"target", {c.target.x, c.target.y, c.target.z}},
                               {"up", {c.up.x, c.up.y, c.up.z}},
                               {"fov_degrees", c.verticalFovDegrees},
                               {"width", c.width},
                               {"height", c.height}});
    }
    return j.dump(2) + "\n";
}

}  // namespace

std::vector<std::string> writeObjScene(const std::string& path, const Scene& scene) {
    scene.validate();
    const fs::path p(path);
    if (p.extension() != ".obj")
        throw InputError(path + ": the export is an OBJ file: give a .obj name");
    const std::string stem = p.stem().string();
    const fs::path folder = p.parent_path();
    const auto beside = [&](const std::string& name) { return (folder / name).string(); };
    std::vector<std::string> warnings;
    std::vector<std::string> objectNames, materialNames, textureFiles;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        objectNames.push_back(
            objName(scene.objects[i].name, "object_" + std::to_string(i + 1), warnings));
    for (size_t i = 0; i < scene.materials.size(); ++i)
        materialNames.push_back(
            objName(scene.materials[i].name, "material_" + std::to_string(i + 1), warnings));
    // Textures as float EXR: linear, lossless, read back as they were.
    for (size_t i = 0; i < scene.textures.size(); ++i)
        textureFiles.push_back(stem + "_texture" + std::to_string(i) + ".exr");
    const std::string environmentFile = stem + "_environment.exr";

    ExportFiles files;
    oiio::WriteOptions exact;
    exact.dataType = "float";
    exact.encoding = oiio::ColorEncoding::Linear;
    for (size_t i = 0; i < scene.textures.size(); ++i)
        files.write(beside(textureFiles[i]), [&](const std::string& f) {
            oiio::writeImage(f, scene.textures[i].image, exact);
        });
    if (scene.environment)
        files.write(beside(environmentFile), [&](const std::string& f) {
            oiio::writeImage(f, scene.environment->radiance, exact);
        });
    files.write(beside(stem + ".mtl"), [&](const std::string& f) {
        files::writeFileAtomic(f, mtlText(scene, materialNames, textureFiles));
    });
    files.write(path, [&](const std::string& f) {
        files::writeFileAtomic(f, objText(scene, stem + ".mtl", objectNames, materialNames));
    });
    files.write(beside(stem + ".json"), [&](const std::string& f) {
        files::writeFileAtomic(f, sceneFileText(scene, stem + ".obj", environmentFile));
    });
    files.done();
    return warnings;
}

}  // namespace appear::openmesh
