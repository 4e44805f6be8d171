// plugins/openmesh write-back (issue 17, point 2): a scene written as OBJ + MTL + textures + a
// scene file reads back as the same scene, byte-stable, with nothing left behind on failure.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sample_files.h"

#include <appear/oiio/image_io.h>
#include <appear/openmesh/scene_io.h>
#include <appear/util/error.h>

namespace appear::openmesh {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A scene with everything the write-back carries: two objects, a glossy textured material with
// a bump map, an emitter, normals and uvs, a point light, an environment and two cameras.
Scene fullScene() {
    Scene s;
    s.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.25f, 0.5f, 1.125f}};
    s.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0.6f, 0.8f}};
    s.mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.5f}};
    s.mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 2, 4}};
    s.mesh.objectIds = {0, 0, 1};
    s.mesh.materialIds = {0, 1, 1};
    s.objects = {{"table"}, {"lamp"}};
    Material wood;
    wood.name = "wood";
    wood.kd = {0.4, 0.3, 0.2}, wood.ks = {0.1, 0.1, 0.1}, wood.g = 350;
    wood.kdTexture = 0, wood.bumpTexture = 1, wood.bumpScale = 0.25;
    Material hot;
    hot.name = "hot";
    hot.kd = {0.1, 0.1, 0.1}, hot.emission = {5, 4, 3};
    s.materials = {wood, hot};
    Image colour(3, 2, 3), height(2, 2, 1);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 3; ++c) colour.at(x, y, c) = 0.1f * float(x + 2 * y + c);
    height.at(1, 1, 0) = 0.75f;
    s.textures = {{"wood.png", colour}, {"height.png", height}};
    s.pointLights = {{"bulb", {0.5, 2, 0.5}, {10, 9, 8}}};
    EnvironmentLight env;
    env.name = "sky";
    env.radiance = Image(4, 2, 3, 0.5f);
    env.scale = 2, env.rotationDegrees = 30;
    s.environment = env;
    Camera a, b;
    a.name = "front", a.eye = {0.5, 0.5, 3}, a.target = {0.5, 0.5, 0}, a.width = 64, a.height = 48;
    b.name = "side", b.eye = {3, 0.5, 0.5}, b.target = {0.5, 0.5, 0.5}, b.verticalFovDegrees = 55;
    s.cameras = {a, b};
    s.validate();
    return s;
}

class SceneExport : public ::testing::Test {
  protected:
    test::ScratchFolder m_scratch{"appear-export"};
    const fs::path& m_dir = m_scratch.path();
};

TEST_F(SceneExport, TheSceneFileReadsBackAsTheSameScene) {
    const Scene s = fullScene();
    EXPECT_TRUE(writeObjScene((m_dir / "x.obj").string(), s).empty());
    for (const char* f :
         {"x.obj", "x.mtl", "x.json", "x_texture0.exr", "x_texture1.exr", "x_environment.exr"})
        EXPECT_TRUE(fs::exists(m_dir / f)) << f;
    const Scene r = readScene((m_dir / "x.json").string()).scene;
    ASSERT_EQ(r.mesh.triangles.size(), s.mesh.triangles.size());
    ASSERT_EQ(r.objects.size(), 2u);
    EXPECT_EQ(r.objects[1].name, "lamp");
    for (size_t t = 0; t < s.mesh.triangles.size(); ++t) {
        EXPECT_EQ(r.objects[size_t(r.mesh.objectIds[t])].name,
                  s.objects[size_t(s.mesh.objectIds[t])].name);
        EXPECT_EQ(r.materials[size_t(r.mesh.materialIds[t])].name,
                  s.materials[size_t(s.mesh.materialIds[t])].name);
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = s.mesh.triangles[t][k], b = r.mesh.triangles[t][k];
            EXPECT_EQ(r.mesh.positions[b], s.mesh.positions[a]);
            EXPECT_EQ(r.mesh.normals[b], s.mesh.normals[a]);
            EXPECT_EQ(r.mesh.uvs[b], s.mesh.uvs[a]);
        }
    }
    const Material& wood = r.materials[0];
    EXPECT_FLOAT_EQ(float(wood.kd.g), 0.3f);
    EXPECT_FLOAT_EQ(float(wood.ks.r), 0.1f);
    EXPECT_EQ(wood.g, 350.0);
    EXPECT_FLOAT_EQ(float(wood.bumpScale), 0.25f);
    ASSERT_NE(wood.kdTexture, kNoTexture);
    ASSERT_NE(wood.bumpTexture, kNoTexture);
    EXPECT_EQ(r.textures[size_t(wood.kdTexture)].image.values(), s.textures[0].image.values());
    EXPECT_EQ(r.textures[size_t(wood.bumpTexture)].image.at(1, 1, 0), 0.75f);
    EXPECT_EQ(r.materials[1].emission.b, 3.0);
    ASSERT_EQ(r.pointLights.size(), 1u);
    EXPECT_EQ(r.pointLights[0].intensity.g, 9.0);
    ASSERT_TRUE(r.environment.has_value());
    EXPECT_EQ(r.environment->scale, 2.0);
    EXPECT_EQ(r.environment->rotationDegrees, 30.0);
    ASSERT_EQ(r.cameras.size(), 2u);
    EXPECT_EQ(r.cameras[1].verticalFovDegrees, 55.0);
    EXPECT_EQ(r.cameras[0].width, 64);
}

// The same scene writes the same bytes; an export of the export is byte-identical.
TEST_F(SceneExport, ExportsAreByteStable) {
    const Scene s = fullScene();
    fs::create_directories(m_dir / "a"), fs::create_directories(m_dir / "b"),
        fs::create_directories(m_dir / "c");
    writeObjScene((m_dir / "a" / "x.obj").string(), s);
    writeObjScene((m_dir / "b" / "x.obj").string(), s);
    writeObjScene((m_dir / "c" / "x.obj").string(),
                  readScene((m_dir / "a" / "x.json").string()).scene);
    for (const char* f : {"x.obj", "x.mtl", "x.json"}) {
        EXPECT_EQ(bytesOf(m_dir / "a" / f), bytesOf(m_dir / "b" / f)) << f;
        EXPECT_EQ(bytesOf(m_dir / "a" / f), bytesOf(m_dir / "c" / f)) << f;
    }
}

TEST_F(SceneExport, TheSamplesCornellBoxRoundTrips) {
    NEED_SAMPLE(box, "cornell_box.json");
    const Scene s = readScene(box).scene;
    writeObjScene((m_dir / "box.obj").string(), s);
    const Scene r = readScene((m_dir / "box.json").string()).scene;
    EXPECT_EQ(r.mesh.triangles.size(), s.mesh.triangles.size());
    EXPECT_EQ(r.objects.size(), s.objects.size());
    EXPECT_EQ(r.materials.size(), s.materials.size());
    EXPECT_EQ(r.cameras[0].eye, s.cameras[0].eye);
    for (size_t i = 0; i < s.materials.size(); ++i)
        EXPECT_FLOAT_EQ(float(r.materials[i].emission.r), float(s.materials[i].emission.r));
}

TEST_F(SceneExport, NamesWithSpacesAreSaidAndBadPathsLeaveNothing) {
    Scene s = fullScene();
    s.objects[0].name = "dining table";
    const std::vector<std::string> w = writeObjScene((m_dir / "x.obj").string(), s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("dining_table"), std::string::npos) << w[0];
    EXPECT_EQ(readScene((m_dir / "x.json").string()).scene.objects[0].name, "dining_table");
    EXPECT_THROW(writeObjScene((m_dir / "x.ply").string(), s), InputError);
    // A folder that does not exist: nothing is written, not even the textures.
    EXPECT_THROW(writeObjScene((m_dir / "missing" / "y.obj").string(), s), InputError);
    EXPECT_FALSE(fs::exists(m_dir / "missing"));
    // The scene file cannot be written (a folder is in its way): the files before it go again.
    fs::create_directories(m_dir / "z.json");
    EXPECT_THROW(writeObjScene((m_dir / "z.obj").string(), s), InputError);
    for (const char* f : {"z.obj", "z.mtl", "z_texture0.exr", "z_environment.exr"})
        EXPECT_FALSE(fs::exists(m_dir / f)) << f;
}

}  // namespace
}  // namespace appear::openmesh
