// appear scene inspect / export: what a scene holds as the renderers see it (objects, materials,
// lights, cameras, the effect plan), and the scene written back as OBJ + MTL + a scene file for
// other tools (Blender, VTK) and for the edits of later issues.

#include <filesystem>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/openmesh/scene_io.h>
#include <appear/render/effect_plan.h>
#include <appear/util/error.h>

#include "usage_error.h"
#include "verbs.h"

namespace appear::cli {
namespace {

nlohmann::json rgbJson(const Rgb& c) {
    return {c.r, c.g, c.b};
}

nlohmann::json sceneJson(const std::string& path, const openmesh::LoadedScene& loaded) {
    const Scene& s = loaded.scene;
    std::vector<size_t> triangles(s.objects.size(), 0), uses(s.materials.size(), 0);
    for (size_t i = 0; i < s.mesh.triangles.size(); ++i)
        ++triangles[size_t(s.mesh.objectIds[i])], ++uses[size_t(s.mesh.materialIds[i])];
    nlohmann::json objects = nlohmann::json::array(), materials = nlohmann::json::array();
    for (size_t i = 0; i < s.objects.size(); ++i)
        objects.push_back({{"name", s.objects[i].name}, {"triangles", triangles[i]}});
    const auto texture = [&](int t) {
        return t == kNoTexture ? nlohmann::json() : nlohmann::json(s.textures[size_t(t)].name);
    };
    for (size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        materials.push_back({{"name", m.name},
                             {"kd", rgbJson(m.kd)},
                             {"ks", rgbJson(m.ks)},
                             {"g", m.g},
                             {"emission", rgbJson(m.emission)},
                             {"kd_texture", texture(m.kdTexture)},
                             {"ks_texture", texture(m.ksTexture)},
                             {"g_texture", texture(m.gTexture)},
                             {"bump_texture", texture(m.bumpTexture)},
                             {"triangles", uses[i]}});
    }
    nlohmann::json cameras = nlohmann::json::array(), lights = nlohmann::json::array();
    for (const Camera& c : s.cameras)
        cameras.push_back({{"name", c.name},
                           {"eye", {c.eye.x, c.eye.y, c.eye.z}},
                           {"target", {c.target.x, c.target.y, c.target.z}},
                           {"fov_degrees", c.verticalFovDegrees},
                           {"width", c.width},
                           {"height", c.height}});
    for (const PointLight& l : s.pointLights)
        lights.push_back({{"name", l.name},
                          {"position", {l.position.x, l.position.y, l.position.z}},
                          {"intensity", rgbJson(l.intensity)}});
    const EffectPlan plan = planEffects(s, 8);
    nlohmann::json decisions = nlohmann::json::array();
    for (const EffectDecision& d : plan.decisions)
        decisions.push_back({{"effect", d.effect}, {"on", d.on}, {"reason", d.reason}});
    return {{"scene", path},
            {"format", loaded.format},
            {"vertices", s.mesh.positions.size()},
            {"triangles", s.mesh.triangles.size()},
            {"normals", !s.mesh.normals.empty()},
            {"uvs", !s.mesh.uvs.empty()},
            {"objects", objects},
            {"materials", materials},
            {"textures", s.textures.size()},
            {"point_lights", lights},
            {"environment", s.environment ? nlohmann::json(s.environment->name) : nlohmann::json()},
            {"cameras", cameras},
            {"plan", decisions},
            {"warnings", loaded.warnings}};
}

void printScene(const nlohmann::json& j) {
    fmt::print("{} ({}): {} triangles, {} vertices{}{}\n", j["scene"].get<std::string>(),
               j["format"].get<std::string>(), j["triangles"].get<size_t>(),
               j["vertices"].get<size_t>(), j["normals"].get<bool>() ? ", normals" : "",
               j["uvs"].get<bool>() ? ", uvs" : "");
    fmt::print("objects ({}):\n", j["objects"].size());
    for (const auto& o : j["objects"])
        fmt::print("  {:<24} {} triangles\n", o["name"].get<std::string>(),
                   o["triangles"].get<size_t>());
    fmt::print("materials ({}):\n", j["materials"].size());
    for (const auto& m : j["materials"]) {
        const auto c = [&](const char* k) {
            return fmt::format("{:.3g} {:.3g} {:.3g}", m[k][0].get<double>(), m[k][1].get<double>(),
                               m[k][2].get<double>());
        };
        fmt::print(
            "  {:<24} kd {}  ks {}  g {:g}{}  ({} triangles)\n", m["name"].get<std::string>(),
            c("kd"), c("ks"), m["g"].get<double>(),
            m["emission"] != nlohmann::json({0.0, 0.0, 0.0}) ? "  emits " + c("emission") : "",
            m["triangles"].get<size_t>());
        for (const char* map : {"kd_texture", "ks_texture", "g_texture", "bump_texture"})
            if (!m[map].is_null())
                fmt::print("  {:<24} {} {}\n", "", map,
                           std::filesystem::path(m[map].get<std::string>()).filename().string());
    }
    fmt::print("point lights: {}; environment: {}; cameras: {}\n", j["point_lights"].size(),
               j["environment"].is_null() ? "none" : j["environment"].get<std::string>(),
               j["cameras"].size());
    fmt::print("effect plan:\n");
    for (const auto& d : j["plan"])
        fmt::print("  {:<28} {:<3}  {}\n", d["effect"].get<std::string>(),
                   d["on"].get<bool>() ? "on" : "off", d["reason"].get<std::string>());
    for (const auto& w : j["warnings"]) fmt::print("warning: {}\n", w.get<std::string>());
}

struct InspectOptions {
    std::string scene;
    bool json = false;
};

struct ExportOptions {
    std::string scene, out;
};

}  // namespace

void addSceneVerb(CLI::App& app, ExitCode& exit) {
    auto* scene = app.add_subcommand("scene", "Inspect scenes and write them back as OBJ + MTL");
    scene->require_subcommand(1);

    auto in = std::make_shared<InspectOptions>();
    auto* inspect = scene->add_subcommand(
        "inspect", "Objects, materials, lights, cameras and the effect plan of a scene");
    inspect->footer(
        "Example:\n"
        "  appear scene inspect ~/.cache/appear/samples/scenes/cornell_box.json");
    inspect->add_option("scene", in->scene, "Scene file (.json) or mesh (.obj, .ply, .off, .stl)")
        ->required();
    inspect->add_flag("--json", in->json, "Print it as JSON");
    inspect->callback([in, &exit] {
        const nlohmann::json j = sceneJson(in->scene, openmesh::readScene(in->scene));
        if (in->json)
            fmt::print("{}\n", j.dump(2));
        else
            printScene(j);
        exit.value = 0;
    });

    auto ex = std::make_shared<ExportOptions>();
    auto* exp = scene->add_subcommand(
        "export", "Write a scene as OBJ + MTL (+ textures) and a scene file for the rest");
    exp->footer(
        "Writes OUT.obj, OUT.mtl, OUT.json (a scene file of OUT.obj with the point lights, the\n"
        "environment and the cameras) and OUT_textureN.exr / OUT_environment.exr. Reading\n"
        "OUT.json gives the same scene back; the same scene always writes the same bytes.\n\n"
        "Example:\n"
        "  appear scene export ~/.cache/appear/samples/scenes/cornell_box.json -o box.obj");
    exp->add_option("scene", ex->scene, "Scene file (.json) or mesh (.obj, .ply, .off, .stl)")
        ->required();
    exp->add_option("-o,--out", ex->out, "The OBJ to write (its .mtl and .json go beside it)")
        ->required();
    exp->callback([ex, &exit] {
        if (std::filesystem::path(ex->out).extension() != ".obj")
            throw UsageError("-o " + ex->out + ": the export is an OBJ file: give a .obj name");
        const openmesh::LoadedScene loaded = openmesh::readScene(ex->scene);
        files::prepareOutputFolder(std::filesystem::path(ex->out).parent_path().string(),
                                   "-o " + ex->out);
        files::requireNotAnInput(ex->out, {ex->scene}, false);
        for (const std::string& w : openmesh::writeObjScene(ex->out, loaded.scene))
            fmt::print(stderr, "scene export: warning: {}\n", w);
        fmt::print("scene export: {} -> {} ({} triangles, {} objects, {} materials)\n", ex->scene,
                   ex->out, loaded.scene.mesh.triangles.size(), loaded.scene.objects.size(),
                   loaded.scene.materials.size());
        exit.value = 0;
    });
}

}  // namespace appear::cli
