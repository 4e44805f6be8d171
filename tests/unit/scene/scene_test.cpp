#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include <appear/scene/scene.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

// One quad (two triangles) of one object with one material, a point light and a camera.
Scene quad() {
    Scene s;
    s.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    s.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    s.mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.mesh.objectIds = {0, 0};
    s.mesh.materialIds = {0, 0};
    s.objects = {{"floor"}};
    Material m;
    m.name = "white";
    s.materials = {m};
    s.pointLights = {{"lamp", {0.5, 0.5, 2}, {10, 10, 10}}};
    Camera c;
    c.name = "front";
    s.cameras = {c};
    return s;
}

// validate() throws an InputError whose message contains `expected`.
void expectRejected(const Scene& s, const std::string& expected) {
    try {
        s.validate();
        ADD_FAILURE() << "accepted; expected an error about: " << expected;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(Scene, AValidSceneAndEveryFaultNamed) {
    EXPECT_NO_THROW(quad().validate());
    const std::vector<std::pair<std::function<void(Scene&)>, std::string>> faults = {
        {[](Scene& s) {
             s.mesh.triangles.clear(), s.mesh.objectIds.clear(), s.mesh.materialIds.clear();
         },
         "no triangles"},
        {[](Scene& s) {
             s.mesh.triangles[1] = {0, 2, 7};
         },
         "triangle 1: vertex 7 of 4"},
        {[](Scene& s) { s.mesh.materialIds[0] = 3; }, "triangle 0: material 3 of 1"},
        {[](Scene& s) { s.mesh.objectIds[1] = -1; }, "triangle 1: object -1 of 1"},
        {[](Scene& s) { s.mesh.objectIds.pop_back(); }, "2 triangles but 1 object"},
        {[](Scene& s) { s.mesh.normals.pop_back(); }, "3 normals for 4 vertices"},
        {[](Scene& s) { s.mesh.positions[2].y = NAN; }, "vertex 2 has a position"},
        {[](Scene& s) { s.mesh.normals[3].x = INFINITY; }, "vertex 3 has a normal"},
        {[](Scene& s) { s.materials[0].g = -1; }, "material 'white': Phong exponent"},
        {[](Scene& s) { s.materials[0].g = 2e4; }, "must be in [0, 10000]"},
        {[](Scene& s) { s.materials[0].kd.g = -0.1; }, "diffuse albedo kd"},
        {[](Scene& s) { s.materials[0].ks.b = NAN; }, "specular albedo ks"},
        {[](Scene& s) { s.materials[0].emission.r = -1; }, "emission"},
        {[](Scene& s) { s.materials[0].kdTexture = 0; }, "kd texture is texture 0 of 0"},
        {[](Scene& s) {
             s.textures.push_back({"rough.png", Image(4, 4, 2)});
             s.materials[0].gTexture = 0;
         },
         "exponent texture 'rough.png' has 2 channels"},
        {[](Scene& s) {
             s.textures.push_back({"wood.png", Image(4, 4, 3)});
             s.materials[0].kdTexture = 0;
             s.mesh.uvs.clear();
         },
         "needs texture coordinates"},
        {[](Scene& s) { s.pointLights[0].intensity.g = -5; }, "point light 'lamp'"},
        {[](Scene& s) { s.cameras[0].target = s.cameras[0].eye; },
         "camera 'front': the eye is at the target"},
        {[](Scene& s) {
             s.cameras[0].up = {0, 0, 3};
         },
         "up is parallel"},
        {[](Scene& s) { s.cameras[0].verticalFovDegrees = 180; }, "field of view"},
        {[](Scene& s) { s.cameras[0].width = 100000; }, "resolution 100000x480"},
        {[](Scene& s) {
             s.environment = EnvironmentLight{"sky", Image(8, 4, 1), 1, 0};
         },
         "environment 'sky': needs a colour map"},
        {[](Scene& s) {
             Image sky(8, 4, 3, 1.0f);
             sky.at(3, 2, 1) = -1;
             s.environment = EnvironmentLight{"sky", sky, 1, 0};
         },
         "negative or not finite"},
    };
    for (const auto& [breakIt, expected] : faults) {
        Scene s = quad();
        breakIt(s);
        expectRejected(s, expected);
    }
    // Allowed: zero-area triangles, no light, no camera, flat shading without normals or uvs.
    Scene s = quad();
    s.mesh.triangles[1] = {0, 0, 0};
    s.pointLights.clear(), s.cameras.clear(), s.mesh.normals.clear(), s.mesh.uvs.clear();
    EXPECT_NO_THROW(s.validate());
}

TEST(Scene, ConservingEnergyKeepsTheMaterialsLook) {
    Material m;
    m.kd = {0.9, 0.45, 0.3};
    m.ks = {0.3, 0.3, 0.3};
    ASSERT_TRUE(conserveEnergy(m));
    EXPECT_NEAR(m.kd.r + m.ks.r, 1.0, 1e-12);  // the brightest channel at the bound
    EXPECT_NEAR(m.kd.g / m.kd.r, 0.5, 1e-12);  // hue and the diffuse-to-specular ratio kept
    EXPECT_NEAR(m.ks.r / m.kd.r, 1.0 / 3, 1e-12);
    Material fine;
    fine.kd = {0.5, 0.5, 0.5}, fine.ks = {0.5, 0.2, 0.1};
    EXPECT_FALSE(conserveEnergy(fine));
    EXPECT_EQ(fine.kd.r, 0.5);
}

TEST(Scene, NegativeRadianceInAPanoramaIsClampedAndCounted) {
    Image map(4, 2, 3, 0.5f);
    map.at(1, 0, 2) = -0.003f, map.at(3, 1, 0) = -0.0001f;
    const NegativeRadiance n = clampNegativeRadiance(map);
    EXPECT_EQ(n.values, 2u);
    EXPECT_FLOAT_EQ(float(n.mostNegative), -0.003f);
    EXPECT_EQ(map.at(1, 0, 2), 0.0f);
    EXPECT_EQ(map.at(0, 0, 0), 0.5f);
    EXPECT_EQ(clampNegativeRadiance(map).values, 0u);
}
