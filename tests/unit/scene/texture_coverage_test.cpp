#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <appear/scene/texture_coverage.h>

using namespace appear;

namespace {

// One triangle per entry of `uvTriangles` (three uvs each), all of material 0, whose kd texture
// is a w x h image with texel (x, y) = (x, y, 0.5) so that a test can see which texel went where.
Scene texturedTriangles(const std::vector<std::vector<glm::vec2>>& uvTriangles, int w, int h) {
    Scene s;
    for (const auto& uvs : uvTriangles) {
        const auto first = unsigned(s.mesh.positions.size());
        for (const glm::vec2& uv : uvs) {
            s.mesh.positions.push_back({uv.x, uv.y, 0});
            s.mesh.uvs.push_back(uv);
        }
        s.mesh.triangles.push_back({first, first + 1, first + 2});
        s.mesh.objectIds.push_back(0);
        s.mesh.materialIds.push_back(0);
    }
    s.objects = {{"model"}};
    Image texture(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = texture.view().pixel(x, y);
            p[0] = float(x), p[1] = float(y), p[2] = 0.5f;
        }
    s.textures = {{"ramp", texture}};
    Material m;
    m.name = "painted";
    m.kd = {1, 1, 1};
    m.kdTexture = 0;
    s.materials = {m};
    return s;
}

// The mask drawn as rows of '#' (covered) and '.', top row first, for readable failures.
std::string picture(const std::vector<uint8_t>& mask, int w) {
    std::string text;
    for (size_t i = 0; i < mask.size(); ++i) {
        text += mask[i] ? '#' : '.';
        if ((i + 1) % size_t(w) == 0) text += '\n';
    }
    return text;
}

const std::vector<glm::vec2> kLeftHalfLow = {{0, 0}, {0.5f, 0}, {0.5f, 1}};
const std::vector<glm::vec2> kLeftHalfHigh = {{0, 0}, {0.5f, 1}, {0, 1}};

}  // namespace

TEST(TextureCoverage, AQuadOverTheLeftHalfCoversExactlyItsTexels) {
    const Scene s = texturedTriangles({kLeftHalfLow, kLeftHalfHigh}, 8, 4);
    EXPECT_EQ(picture(kdTextureCoverage(s, 0), 8),
              "####....\n"
              "####....\n"
              "####....\n"
              "####....\n");
}

TEST(TextureCoverage, VIsUpAsTheRendererSamplesIt) {
    // The top quarter of v (0.75..1) is the image's top row.
    const Scene s =
        texturedTriangles({{{0, 0.75f}, {1, 0.75f}, {1, 1}}, {{0, 0.75f}, {1, 1}, {0, 1}}}, 4, 4);
    EXPECT_EQ(picture(kdTextureCoverage(s, 0), 4),
              "####\n"
              "....\n"
              "....\n"
              "....\n");
}

TEST(TextureCoverage, UvsWrapAsRepeatAddressing) {
    // The same left half shifted by whole tiles (u + 3, v - 2) covers the same texels.
    std::vector<std::vector<glm::vec2>> shifted = {kLeftHalfLow, kLeftHalfHigh};
    for (auto& t : shifted)
        for (glm::vec2& uv : t) uv += glm::vec2(3, -2);
    EXPECT_EQ(kdTextureCoverage(texturedTriangles(shifted, 8, 4), 0),
              kdTextureCoverage(texturedTriangles({kLeftHalfLow, kLeftHalfHigh}, 8, 4), 0));
    // A triangle across the right edge covers texels on both sides of it.
    const Scene across = texturedTriangles({{{0.8f, 0.1f}, {1.2f, 0.1f}, {1.0f, 0.9f}}}, 10, 10);
    const std::vector<uint8_t> mask = kdTextureCoverage(across, 0);
    EXPECT_TRUE(mask[5 * 10 + 9]) << picture(mask, 10);
    EXPECT_TRUE(mask[5 * 10 + 0]) << picture(mask, 10);
    EXPECT_FALSE(mask[5 * 10 + 5]) << picture(mask, 10);
}

TEST(TextureCoverage, ATriangleSmallerThanATexelStillCounts) {
    // Inside texel (2, 1) of an 8 x 4 texture, its centre outside the triangle.
    const float u = 2.1f / 8, v = 1 - 1.1f / 4, d = 0.01f / 8;
    const std::vector<uint8_t> mask =
        kdTextureCoverage(texturedTriangles({{{u, v}, {u + d, v}, {u, v - d}}}, 8, 4), 0);
    EXPECT_EQ(picture(mask, 8),
              "........\n"
              "..#.....\n"
              "........\n"
              "........\n");
}

TEST(TextureCoverage, ATriangleRepeatingTheTextureManyTimesCoversAll) {
    // A floor tiled 100 x 100 times by one triangle: every texel shows.
    const std::vector<uint8_t> mask =
        kdTextureCoverage(texturedTriangles({{{0, 0}, {100, 0}, {0, 100}}}, 16, 16), 0);
    EXPECT_EQ(std::count(mask.begin(), mask.end(), uint8_t(1)), 256);
    // A thin sliver along the diagonal, repeated 8 times: rasterised, not all.
    const std::vector<uint8_t> sliver =
        kdTextureCoverage(texturedTriangles({{{0, 0}, {8, 8}, {8.02f, 8}}}, 16, 16), 0);
    EXPECT_LT(std::count(sliver.begin(), sliver.end(), uint8_t(1)), 64) << picture(sliver, 16);
    EXPECT_GT(std::count(sliver.begin(), sliver.end(), uint8_t(1)), 15) << picture(sliver, 16);
}

TEST(TextureCoverage, NoTextureOrNoUvsGivesAnEmptyMask) {
    Scene s = texturedTriangles({kLeftHalfLow}, 4, 4);
    s.mesh.uvs.clear();
    EXPECT_TRUE(kdTextureCoverage(s, 0).empty());
    s = texturedTriangles({kLeftHalfLow}, 4, 4);
    s.materials[0].kdTexture = kNoTexture;
    EXPECT_TRUE(kdTextureCoverage(s, 0).empty());
}

TEST(ReflectanceAtlas, TexturesTimesKdStackedWithTheirCoverageAsAlpha) {
    // Material 0 (kd 0.5 on the 8 x 4 ramp) on the left half, material 1 (kd 1 on a 4 x 2 ramp)
    // on all of its texture, material 2 untextured, material 3 unused.
    Scene s = texturedTriangles(
        {kLeftHalfLow, kLeftHalfHigh, {{0, 0}, {4, 0}, {0, 4}}, kLeftHalfLow}, 8, 4);
    s.materials[0].kd = {0.5, 0.5, 0.5};
    Image small(4, 2, 1, 0.25f);
    s.textures.push_back({"grey", small});
    Material second = s.materials[0], plain = s.materials[0], unused = s.materials[0];
    second.name = "second", second.kd = {1, 1, 1}, second.kdTexture = 1;
    plain.name = "plain", plain.kdTexture = kNoTexture;
    unused.name = "unused";
    s.materials.insert(s.materials.end(), {second, plain, unused});
    s.mesh.materialIds = {0, 0, 1, 2};
    ASSERT_NO_THROW(s.validate());

    const ReflectanceAtlas atlas = reflectanceAtlas(s);
    ASSERT_EQ(atlas.parts.size(), 2u);
    EXPECT_EQ(atlas.untexturedMaterials, 1u);
    EXPECT_EQ(atlas.parts[0].material, "painted");
    EXPECT_EQ(atlas.parts[0].top, 0);
    EXPECT_EQ(atlas.parts[0].coveredTexels, 16u);
    EXPECT_EQ(atlas.parts[1].material, "second");
    EXPECT_EQ(atlas.parts[1].top, 4);
    EXPECT_EQ(atlas.parts[1].coveredTexels, 8u);
    ASSERT_EQ(atlas.rgba.width(), 8);
    ASSERT_EQ(atlas.rgba.height(), 6);
    ASSERT_EQ(atlas.rgba.channels(), 4);
    const ConstImageView v = atlas.rgba.view();
    // The ramp times kd 0.5, covered on the left only.
    EXPECT_FLOAT_EQ(v.at(3, 2, 0), 1.5f);
    EXPECT_FLOAT_EQ(v.at(3, 2, 1), 1.0f);
    EXPECT_FLOAT_EQ(v.at(3, 2, 3), 1.0f);
    EXPECT_FLOAT_EQ(v.at(4, 2, 3), 0.0f);
    // The grey texture as grey RGB, all covered; the padding to its right transparent.
    EXPECT_FLOAT_EQ(v.at(1, 5, 0), 0.25f);
    EXPECT_FLOAT_EQ(v.at(1, 5, 2), 0.25f);
    EXPECT_FLOAT_EQ(v.at(3, 5, 3), 1.0f);
    EXPECT_FLOAT_EQ(v.at(4, 5, 3), 0.0f);
}

TEST(ReflectanceAtlas, AnUntexturedModelGivesNone) {
    Scene s = texturedTriangles({kLeftHalfLow}, 4, 4);
    s.materials[0].kdTexture = kNoTexture;
    const ReflectanceAtlas atlas = reflectanceAtlas(s);
    EXPECT_TRUE(atlas.parts.empty());
    EXPECT_TRUE(atlas.rgba.empty());
    EXPECT_EQ(atlas.untexturedMaterials, 1u);
}

TEST(TextureCoverage, UvsFarFromTheOriginStayFiniteAndWrap) {
    // 10^12 tiles away, and a sliver spanning 10^15 tiles along u: no overflow, sane masks.
    std::vector<std::vector<glm::vec2>> far = {kLeftHalfLow, kLeftHalfHigh};
    for (auto& t : far)
        for (glm::vec2& uv : t) uv += glm::vec2(1e6f, -1e6f);
    EXPECT_EQ(kdTextureCoverage(texturedTriangles(far, 8, 4), 0),
              kdTextureCoverage(texturedTriangles({kLeftHalfLow, kLeftHalfHigh}, 8, 4), 0));
    const std::vector<uint8_t> sliver =
        kdTextureCoverage(texturedTriangles({{{0, 0.5f}, {1e15f, 0.5f}, {1e15f, 0.6f}}}, 8, 4), 0);
    EXPECT_EQ(sliver.size(), 32u);
    EXPECT_GT(std::count(sliver.begin(), sliver.end(), uint8_t(1)), 0) << picture(sliver, 8);
    // A sliver between row centres reaching 10^35 tiles away: its centroid, wrapped, counts.
    const std::vector<uint8_t> between = kdTextureCoverage(
        texturedTriangles({{{0, 0.55f}, {1e35f, 0.55f}, {1e35f, 0.6f}}}, 8, 4), 0);
    EXPECT_EQ(std::count(between.begin(), between.end(), uint8_t(1)), 1) << picture(between, 8);
}
