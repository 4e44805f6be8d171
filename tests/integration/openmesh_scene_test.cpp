// plugins/openmesh: scene files read into core's Scene, on the samples' Cornell box and CGAL
// meshes and on small files written here, with every reader fault named.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sample_files.h"

#include <appear/oiio/image_io.h>
#include <appear/openmesh/scene_io.h>
#include <appear/util/error.h>

namespace appear::openmesh {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
  protected:
    std::string write(const std::string& name, const std::string& text) const {
        const std::string p = (m_dir / name).string();
        std::ofstream(p) << text;
        return p;
    }
    // readScene throws an InputError whose message has the path and `expected`.
    static void expectRejected(const std::string& path, const std::string& expected) {
        try {
            readScene(path);
            ADD_FAILURE() << path << " accepted; expected: " << expected;
        } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(expected), std::string::npos) << m;
            EXPECT_NE(m.find(fs::path(path).filename().string()), std::string::npos) << m;
        }
    }
    test::ScratchFolder m_scratch{"appear-scene"};
    const fs::path& m_dir = m_scratch.path();
};

int objectNamed(const Scene& s, const std::string& name) {
    for (size_t i = 0; i < s.objects.size(); ++i)
        if (s.objects[i].name == name) return int(i);
    return -1;
}

TEST_F(SceneFiles, TheCornellBoxKeepsItsObjectsAndMaterials) {
    NEED_SAMPLE(box, "cornell_box.obj");
    const LoadedScene l = readScene(box);
    const Scene& s = l.scene;
    EXPECT_EQ(l.format, "obj");
    for (const char* name : {"floor", "light", "ceiling", "back_wall", "green_wall", "red_wall",
                             "short_block", "tall_block"})
        EXPECT_GE(objectNamed(s, name), 0) << name;
    // The front wall's face is commented out in the file: an object without faces is not kept.
    EXPECT_EQ(objectNamed(s, "front_wall"), -1);
    EXPECT_EQ(s.objects.size(), 8u);
    ASSERT_EQ(s.materials.size(), 5u);  // white, red, green, blue, light
    EXPECT_EQ(s.materials[1].name, "red");
    EXPECT_EQ(s.materials[1].kd.r, 1.0);
    EXPECT_EQ(s.materials[1].kd.g, 0.0);
    // The light's triangles carry the "light" material and the light object.
    const int light = objectNamed(s, "light");
    int lightTriangles = 0;
    for (size_t t = 0; t < s.mesh.triangleCount(); ++t)
        if (s.mesh.objectIds[t] == light) {
            ++lightTriangles;
            EXPECT_EQ(s.materials[size_t(s.mesh.materialIds[t])].name, "light");
        }
    EXPECT_EQ(lightTriangles, 2);  // one quad
    // This file puts its light's emission in Ka, which MTL does not define as emission: read as
    // it is (the scene file's overrides give it light).
    EXPECT_FALSE(s.materials[4].emits());
    EXPECT_TRUE(s.mesh.normals.empty());
    EXPECT_GT(s.mesh.triangleCount(), 30u);
    EXPECT_TRUE(l.warnings.empty()) << l.warnings.front();
}

TEST_F(SceneFiles, ObjGroupsPhongExponentsEmissionAndTextures) {
    Image texture(2, 2, 3, 0.5f);
    oiio::writeImage((m_dir / "wood.png").string(), texture.view());
    write("m.mtl",
          "newmtl glossy\nKd 0.4 0.3 0.2\nKs 0.2 0.2 0.2\nNs 5000\nmap_Kd wood.png\n"
          "newmtl hot\nKd 0.1 0.1 0.1\nKe 5 4 3\n"
          "newmtl bright\nKd 0.9 0.9 0.9\nKs 0.5 0.5 0.5\nNs 200000\n");
    const std::string obj =
        write("scene.obj",
              "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "vn 0 0 1\no table\nusemtl glossy\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"
              "g lamp\nusemtl hot\nf 1/1/1 3/3/1 4/4/1\n"
              "o shelf\nusemtl bright\nf 1/1/1 2/2/1 3/3/1\n");
    const LoadedScene l = readScene(obj);
    const Scene& s = l.scene;
    ASSERT_EQ(s.objects.size(), 3u);
    EXPECT_EQ(s.objects[0].name, "table");
    EXPECT_EQ(s.objects[1].name, "lamp");
    EXPECT_EQ(s.mesh.triangleCount(), 4u);  // the quad as a fan of two
    EXPECT_EQ(s.mesh.objectIds[0], 0);
    EXPECT_EQ(s.mesh.objectIds[2], 1);
    const Material& glossy = s.materials[0];
    EXPECT_EQ(glossy.g, 5000.0);
    ASSERT_EQ(glossy.kdTexture, 0);
    // The 8-bit PNG is sRGB-encoded: 0.5 linear was stored as 188/255 and comes back linear.
    EXPECT_NEAR(s.textures[0].image.at(0, 0, 0), 0.5f, 0.01f);
    EXPECT_EQ(s.materials[1].emission.r, 5.0);
    EXPECT_EQ(s.mesh.normals.size(), s.mesh.positions.size());
    EXPECT_EQ(s.mesh.uvs.size(), s.mesh.positions.size());
    // Ns beyond 10^4 clamped, kd + ks > 1 scaled: both said.
    const Material& bright = s.materials[2];
    EXPECT_EQ(bright.g, 1e4);
    EXPECT_NEAR(bright.kd.r + bright.ks.r, 1.0, 1e-6);
    ASSERT_EQ(l.warnings.size(), 2u);
    EXPECT_NE(l.warnings[0].find("Ns 200000"), std::string::npos) << l.warnings[0];
    EXPECT_NE(l.warnings[1].find("conserve energy"), std::string::npos) << l.warnings[1];
    // Without the energy policy the file's albedos stay.
    SceneReadOptions keep;
    keep.conserveEnergy = false;
    EXPECT_NEAR(readScene(obj, keep).scene.materials[2].kd.r, 0.9, 1e-6);
}

TEST_F(SceneFiles, OpenMeshFormatsAndTheirNormals) {
    const std::string ply =
        write("tri.ply",
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
    const LoadedScene l = readScene(ply);
    EXPECT_EQ(l.format, "ply");
    ASSERT_EQ(l.scene.objects.size(), 1u);
    EXPECT_EQ(l.scene.objects[0].name, "tri");
    EXPECT_EQ(l.scene.mesh.triangleCount(), 1u);
    ASSERT_EQ(l.scene.mesh.normals.size(), 3u);
    EXPECT_EQ(l.scene.mesh.normals[1].z, 1.0f);
    const std::string off =
        write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
    const LoadedScene q = readScene(off);
    EXPECT_EQ(q.scene.mesh.triangleCount(), 2u);
    EXPECT_TRUE(q.scene.mesh.normals.empty());
}

TEST_F(SceneFiles, TheSamplesCgalMeshesRead) {
    NEED_SAMPLE(bunny, "bunny00.off");
    const LoadedScene l = readScene(bunny);
    EXPECT_EQ(l.scene.objects[0].name, "bunny00");
    EXPECT_GT(l.scene.mesh.triangleCount(), 1000u);
}

TEST_F(SceneFiles, TheCornellBoxSceneFileGivesItLightAndACamera) {
    NEED_SAMPLE(file, "cornell_box.json");
    const LoadedScene l = readScene(file);
    const Scene& s = l.scene;
    EXPECT_EQ(l.format, "json");
    int light = -1, white = -1;
    for (size_t i = 0; i < s.materials.size(); ++i) {
        if (s.materials[i].name == "light") light = int(i);
        if (s.materials[i].name == "white") white = int(i);
    }
    ASSERT_GE(light, 0);
    EXPECT_EQ(s.materials[size_t(light)].emission.r, 17.0);
    EXPECT_EQ(s.materials[size_t(white)].kd.g, 0.73);
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].name, "front");
    EXPECT_EQ(s.cameras[0].eye.z, -800.0);
    EXPECT_EQ(s.objects.size(), 8u);
}

TEST_F(SceneFiles, SceneFilesMergeMeshesAssignMaterialsAndAddLights) {
    write("a.mtl", "newmtl paint\nKd 0.2 0.4 0.6\n");
    write("a.obj", "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\no tri\nusemtl paint\nf 1 2 3\n");
    write("b.off", "OFF\n3 1 0\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n");
    const std::string json = write("scene.json", R"({
      "appear_scene": 1,
      "meshes": [{"file": "a.obj"}, {"file": "b.off"}],
      "materials": {"paint": {"ks": [0.1, 0.1, 0.1], "g": 80}, "gold": {"kd": [0.4, 0.3, 0.1]}},
      "objects": {"b": {"material": "gold"}},
      "point_lights": [{"name": "bulb", "position": [0, 0, 5], "intensity": [3, 3, 3]}],
      "cameras": [{"eye": [0, 0, 4], "target": [0, 0, 0], "fov_degrees": 30, "width": 320, "height": 200}]
    })");
    const Scene s = readScene(json).scene;
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[1].name, "b");
    EXPECT_EQ(s.mesh.triangleCount(), 2u);
    EXPECT_EQ(s.mesh.triangles[1], glm::uvec3(3, 4, 5));  // the second mesh's vertices follow
    const Material& paint = s.materials[size_t(s.mesh.materialIds[0])];
    EXPECT_EQ(paint.name, "paint");
    EXPECT_NEAR(paint.kd.g, 0.4, 1e-6);  // kept from the MTL
    EXPECT_EQ(paint.g, 80.0);            // overridden
    EXPECT_EQ(s.materials[size_t(s.mesh.materialIds[1])].name, "gold");
    ASSERT_EQ(s.pointLights.size(), 1u);
    EXPECT_EQ(s.pointLights[0].intensity.g, 3.0);
    EXPECT_EQ(s.cameras[0].name, "camera 1");
    EXPECT_EQ(s.cameras[0].width, 320);
}

TEST_F(SceneFiles, SceneFileFaultsNameTheirField) {
    write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string head = R"({"appear_scene": 1, "meshes": [{"file": "a.obj"}])";
    const std::vector<std::pair<std::string, std::string>> faults = {
        {"{", "not JSON"},
        {R"({"appear_scene": 2, "meshes": [{"file": "a.obj"}]})", "appear_scene must be 1"},
        {R"({"appear_scene": 1})", "meshes must list at least one mesh file"},
        {R"({"appear_scene": 1, "meshes": [{"file": "gone.obj"}]})", "gone.obj: no such file"},
        {head + R"(, "cameras": [{"eye": [0, 0, 4], "fov": 30}]})",
         "cameras[0].fov is not a field here"},
        {head + R"(, "cameras": [{"eye": [0, 4]}]})", "cameras[0].eye must be three numbers"},
        {head + R"(, "cameras": [{"eye": [0, 0, 0], "target": [0, 0, 0]}]})",
         "the eye is at the target"},
        {head + R"(, "cameras": [{"width": 1.5}]})", "cameras[0].width must be a whole number"},
        {head + R"(, "objects": {"nothing": {"material": "default"}}})",
         "objects.nothing names no object"},
        {head + R"(, "objects": {"object 1": {"material": "chrome"}}})",
         "objects.object 1.material 'chrome' is no material"},
        {head + R"(, "materials": {"default": {"g": -3}}})", "Phong exponent"},
        {head + R"(, "materials": {"default": {"shininess": 3}}})",
         "materials.default.shininess is not a field here"},
        {head + R"(, "point_lights": [{"position": [0, 0, 1]}]})",
         "point_lights[0] needs \"position\" and \"intensity\""},
        {head + R"(, "environment": {"file": "sky.exr"}})", "sky.exr"},
        {head + R"(, "extra": 1})", "extra is not a field here"},
    };
    for (size_t i = 0; i < faults.size(); ++i)
        expectRejected(write("bad" + std::to_string(i) + ".json", faults[i].first),
                       faults[i].second);
}

TEST_F(SceneFiles, EveryFaultIsNamed) {
    expectRejected((m_dir / "absent.obj").string(), "no such file");
    expectRejected(write("scene.fbx", "x"), "unknown scene format '.fbx'");
    expectRejected(
        write("nomtl.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n"),
        "gone.mtl");
    write("t.mtl", "newmtl a\nKd 1 1 1\nmap_Kd missing.png\n");
    expectRejected(
        write("notex.obj",
              "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl a\nf 1/1 2/1 3/1\n"),
        "missing.png");
    expectRejected(write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "vertex 9 of 3");
    // tinyobjloader reads "nan" as 0 but overflows to infinity.
    expectRejected(write("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n"),
                   "vertex 1 has a position");
    expectRejected(write("empty.obj", "# nothing\n"), "no triangles");
    write("neg.mtl", "newmtl a\nKd -1 0.5 0.5\n");
    expectRejected(
        write("neg.obj", "mtllib neg.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n"),
        "diffuse albedo kd");
    expectRejected(
        write("broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n"),
        "cannot be read as ply");
    expectRejected(write("broken.off", "OFF\n3 1 0\n0 0 0\n"), "off");
}

// What the fuzz target found OpenMesh 9 doing with damaged headers (a crash, endless loops, 41 GB
// reserved): each is refused before OpenMesh sees it, naming the file.
TEST_F(SceneFiles, DamagedHeadersAreRefusedBeforeOpenMeshReadsThem) {
    const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    expectRejected(write("misspelt.ply",
                         "ply\nformat ascii 1.0\nelemement face 1\nproperty list uchar int "
                         "vertex_indices\nend_header\n" +
                             body),
                   "unknown 'elemement'");
    expectRejected(write("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
                   "a property before any element");
    expectRejected(write("format.ply",
                         "ply\nformat ascii ).0\nelement vertex 3\nproperty float x\n"
                         "end_header\n" +
                             body),
                   "the format must be");
    expectRejected(write("type.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty flot x\n"
                         "end_header\n" +
                             body),
                   "a known type");
    expectRejected(write("many.ply",
                         "ply\nformat ascii 1.0\nelement vertex 900000\nproperty float x\n"
                         "end_header\n" +
                             body),
                   "the file can hold");
    expectRejected(write("huge.off", "OFF\n4294967295 1 0\n" + body), "the file can hold");
    expectRejected(write("words.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"),
                   "'zero' is not a finite number");
    expectRejected(write("binary.off", "OFF BINARY\n"), "binary OFF");
    // Counts on the magic's line, which OpenMesh skips (it took the next line's damaged count of
    // 10^80 faces, under the fuzz target, and ran out of memory).
    expectRejected(write("oneline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   "the counts are on the OFF line");
    expectRejected(write("fuzzed.off", "OFF 0 0\n1 0" + std::string(80, '6') + " 0\n1\n4\n"),
                   "the counts are on the OFF line");
    std::string stl(84, '\0');
    stl[80] = '\xff', stl[81] = '\xff', stl[82] = '\xff', stl[83] = '\x0f';
    expectRejected(write("short.stl", stl), "more than the file holds");
}

}  // namespace
}  // namespace appear::openmesh
