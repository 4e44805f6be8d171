#include <appear/ocio/ManifoldTransform.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/ocio/Bake.h>
#include <appear/ocio/Config.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear::ocio {
namespace {

const Manifold& curve() {
    static const Manifold m = [] {
        Manifold out = test::syntheticManifold(SyntheticShape::Sine, 1, ReductionMethod::Mds, 2);
        out.info().className = "sine";
        return out;
    }();
    return m;
}

ManifoldTransformRcPtr transform(ManifoldStyle style = MANIFOLD_STYLE_PROJECT) {
    auto t = ManifoldTransform::Create();
    t->setManifold(curve());
    t->setStyle(style);
    return t;
}

TEST(ManifoldTransform, ValidateThrowsOcioExceptionsWithTheProblem) {
    auto t = ManifoldTransform::Create();
    EXPECT_THROW(t->validate(), OCIO::Exception);  // no manifold
    t = transform();
    t->validate();
    t->setStrength(1.2);
    try {
        t->validate();
        FAIL() << "strength 1.2 accepted";
    } catch (const OCIO::Exception& e) {
        EXPECT_NE(std::string(e.what()).find("strength"), std::string::npos) << e.what();
    }
    t->setStrength(0.5);
    t->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    EXPECT_THROW(t->validate(), OCIO::Exception);  // a projection has no inverse
    EXPECT_THROW(ManifoldStyleFromString("blur"), OCIO::Exception);
    EXPECT_EQ(ManifoldStyleFromString("shift"), MANIFOLD_STYLE_SHIFT);
}

TEST(ManifoldTransform, CacheIdFollowsEveryParameterAndOperatorPrintsThem) {
    auto a = transform(), b = transform();
    EXPECT_EQ(a->getCacheID(), b->getCacheID());
    b->setStrength(0.7);
    EXPECT_NE(a->getCacheID(), b->getCacheID());
    auto c = a->createEditableCopy();
    std::vector<Rgb> nodes = curve().nodes();
    nodes[3].r += 0.01;
    c->setManifold(Manifold(curve().space(), 1, curve().width(), 1, nodes, curve().density()));
    EXPECT_NE(a->getCacheID(), c->getCacheID());
    std::ostringstream os;
    os << *b;
    EXPECT_NE(os.str().find("style=project"), std::string::npos) << os.str();
    EXPECT_NE(os.str().find("strength=0.7"), std::string::npos) << os.str();
    EXPECT_NE(os.str().find("sine"), std::string::npos) << os.str();
}

TEST(ManifoldTransform, NearEqualLooksHaveDifferentCacheIds) {
    // 0.7 and 0.7000001 agree to 6 significant digits: an id printed at that precision mixed
    // them up, and a cache keyed by it would hand one look's table to the other.
    auto a = transform(), b = transform();
    a->setStrength(0.7), b->setStrength(0.7000001);
    EXPECT_NE(a->getCacheID(), b->getCacheID());
    a->setStrength(0.7), b->setStrength(0.7);
    EXPECT_EQ(a->getCacheID(), b->getCacheID());
    const double s1[2] = {0.25, -0.1}, s2[2] = {0.25, std::nextafter(-0.1, 0.0)};
    a->setShift(s1), b->setShift(s2);
    EXPECT_NE(a->getCacheID(), b->getCacheID());
    a->setRadius(0.1), b->setShift(s1), b->setRadius(0.1 + 1e-12);
    EXPECT_NE(a->getCacheID(), b->getCacheID());
}

TEST(ManifoldTransform, InverseEncodeIsDecodeAndInverseShiftGoesBack) {
    auto enc = transform(MANIFOLD_STYLE_ENCODE);
    auto dec = enc->createEditableCopy();
    dec->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    auto fwd = enc->getProcessor(), back = dec->getProcessor();
    float px[3] = {0.4f, 0.3f, 0.2f};
    fwd->applyRGB(px);
    back->applyRGB(px);
    EXPECT_NEAR(px[0], 0.4f, 1e-4);
    EXPECT_NEAR(px[1], 0.3f, 1e-4);
    EXPECT_NEAR(px[2], 0.2f, 1e-4);
    auto shift = transform(MANIFOLD_STYLE_SHIFT);
    const double dt[2] = {0.1, 0};
    shift->setShift(dt);
    auto unshift = shift->createEditableCopy();
    unshift->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    const Rgb on = curve().evaluateLinear(0.5);
    float q[3] = {float(on.r), float(on.g), float(on.b)};
    shift->getProcessor()->applyRGB(q);
    unshift->getProcessor()->applyRGB(q);
    EXPECT_NEAR(q[0], on.r, 1e-3);
    EXPECT_NEAR(q[1], on.g, 1e-3);
}

TEST(ManifoldProcessor, AppliesToPackedRgbaKeepingAlphaAndRejectsOtherLayouts) {
    auto p = transform()->getProcessor();
    std::vector<float> img = {0.5f, 0.2f, 0.1f, 0.25f, 0.1f, 0.6f, 0.3f, 1.0f};
    std::vector<float> expect = img;
    p->applyRGB(&expect[0]);
    p->applyRGB(&expect[4]);
    OCIO::PackedImageDesc desc(img.data(), 2, 1, 4);
    p->apply(desc, 2);
    for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(img[size_t(i)], expect[size_t(i)]) << i;
    EXPECT_FLOAT_EQ(img[3], 0.25f);
    std::vector<uint8_t> bytes(6);
    OCIO::PackedImageDesc u8(bytes.data(), 2, 1, OCIO::CHANNEL_ORDERING_RGB, OCIO::BIT_DEPTH_UINT8,
                             1, 3, 6);
    EXPECT_THROW(p->apply(u8), OCIO::Exception);
}

TEST(ManifoldProcessor, BothQualitiesGiveFiniteOutputForHardInputsAndAgreeOnOrdinaryOnes) {
    auto t = transform();
    t->setStrength(0.7);
    t->setRadius(10);
    const auto exact = t->getProcessor(MANIFOLD_PROCESSOR_EXACT);
    const auto table = t->getProcessor(MANIFOLD_PROCESSOR_TABLE, 33);
    const float inf = std::numeric_limits<float>::infinity(),
                nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> hard = {0,   0,    0,    -0.5f, -1,   -0.2f, 16,    16,     16, 40, 2, 0.1f,
                               nan, 0.5f, 0.5f, inf,   -inf, 0.3f,  1e30f, 1e-30f, 0,  1,  1, 1};
    for (const auto& p : {exact, table}) {
        std::vector<float> buf = hard;
        OCIO::PackedImageDesc d(buf.data(), long(buf.size() / 3), 1, 3);
        p->apply(d, 2);
        for (float v : buf) EXPECT_TRUE(std::isfinite(v));
    }
    // Ordinary colours: the table is within a few CIEDE2000 of the exact look (33^3 here).
    Rng rng(7);
    double worst = 0;
    for (int i = 0; i < 200; ++i) {
        float a[3] = {float(rng.uniformDouble()), float(rng.uniformDouble()),
                      float(rng.uniformDouble())};
        float b[3] = {a[0], a[1], a[2]};
        exact->applyRGB(a);
        table->applyRGB(b);
        worst = std::max(worst, deltaE2000(linearRgbToLab({a[0], a[1], a[2]}),
                                           linearRgbToLab({b[0], b[1], b[2]})));
    }
    EXPECT_LT(worst, 5.0);
}

TEST(Bake, StockOcioReadsTheClfAndAppliesWhatTheCoreTableComputes) {
    auto t = transform();
    t->setStrength(0.7);
    t->setRadius(10);
    BakeOptions o;
    o.size = 17;
    o.nthreads = 2;
    const LookTable table = TabulateTransform(*t, o);
    const std::string clf = WriteCLF(TableToTransforms(table, o, "test"));
    EXPECT_NE(clf.find("<LUT3D"), std::string::npos);
    EXPECT_NE(clf.find("<Range"), std::string::npos);
    // Read it back through OCIO's own CLF reader.
    const std::string path = testing::TempDir() + "/appear_bake_test.clf";
    { std::ofstream(path) << clf; }
    auto cfg = OCIO::Config::CreateRaw();
    auto file = OCIO::FileTransform::Create();
    file->setSrc(path.c_str());
    auto cpu = cfg->getProcessor(file)->getDefaultCPUProcessor();
    Rng rng(2);
    for (int i = 0; i < 200; ++i) {
        const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
        float px[3] = {float(c.r), float(c.g), float(c.b)};
        cpu->applyRGB(px);
        const Rgb want = table.apply(c, LutInterpolation::Tetrahedral);
        EXPECT_NEAR(px[0], want.r, 2e-4) << c;
        EXPECT_NEAR(px[1], want.g, 2e-4) << c;
        EXPECT_NEAR(px[2], want.b, 2e-4) << c;
    }
    // HDR input does not clamp at 1: a colour far from the manifold at 8x white comes back.
    float hdr[3] = {8.0f, 8.0f, 8.0f};
    cpu->applyRGB(hdr);
    EXPECT_NEAR(hdr[0], 8.0f, 0.05f);
}

TEST(Config, AFreshConfigValidatesAndHoldsTheLook) {
    auto cfg = CreateManifoldConfig({{"sine_project", "sine_project.clf", "d", true, ""}});
    EXPECT_NO_THROW(cfg->validate());
    EXPECT_NE(cfg->getLook("sine_project"), nullptr);
    EXPECT_NE(cfg->getColorSpace("sine_project (sRGB)"), nullptr);
    EXPECT_STREQ(cfg->getColorSpace(OCIO::ROLE_SCENE_LINEAR)->getName(), kLinearSpace);
}

}  // namespace
}  // namespace appear::ocio
