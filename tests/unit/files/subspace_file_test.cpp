#include <gtest/gtest.h>

#include <cmath>

#include <zlib.h>

#include <appear/color/srgb.h>
#include <appear/files/subspace_file.h>
#include <appear/subspace/alignment_graph.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// A small hand-made subspace: resolution 4, two basis vectors, three training images.
files::SubspaceFile sample() {
    files::SubspaceFile f;
    Subspace& s = f.subspace;
    s.resolution = 4, s.colourWeight = 0.25, s.canvasSize = 16;
    s.background[0] = 1, s.background[1] = 0.5f, s.background[2] = 0.25f;
    const size_t d = size_t(s.dimension());
    s.mean.resize(d);
    for (size_t i = 0; i < d; ++i) s.mean[i] = float(std::sin(double(i)));
    s.basis.assign(2, std::vector<float>(d, 0.0f));
    s.basis[0][3] = 1, s.basis[1][70] = 1;
    s.eigenvalues = {0.5, 0.125};
    s.totalVariance = 0.7, s.colourVariance = 0.2, s.deformationVariance = 0.5;
    s.coordinates = {{0.1f, -0.2f}, {0.3f, 0.0f}, {-0.4f, 0.2f}};
    s.reference = Image(16, 16, 4, 0.5f);
    s.reference.at(3, 4, 3) = 0.0f;
    f.record.images = {"a.png", "b.png", "c.png", "d.png"};
    f.record.kept = {true, true, false, true};
    f.record.ssim = {1.0, 0.8, 0.1, 0.6};
    f.record.reference = 0;
    f.record.alignment = "r=0.3125";
    return f;
}

bool refused(const std::string& bytes, const std::string& reason) {
    try {
        (void)files::decodeSubspaceFile(bytes, "x.subspace");
    } catch (const InputError& e) {
        return std::string(e.what()).find(reason) != std::string::npos &&
               std::string(e.what()).find("x.subspace") == 0;
    }
    return false;
}

TEST(SubspaceFile, RoundTripsExactly) {
    const files::SubspaceFile f = sample();
    const files::SubspaceFile g = files::decodeSubspaceFile(files::encodeSubspaceFile(f));
    EXPECT_EQ(g.subspace.resolution, 4);
    EXPECT_EQ(g.subspace.colourWeight, 0.25);
    EXPECT_EQ(g.subspace.canvasSize, 16);
    EXPECT_EQ(g.subspace.background[1], 0.5f);
    EXPECT_EQ(g.subspace.mean, f.subspace.mean);
    EXPECT_EQ(g.subspace.basis, f.subspace.basis);
    EXPECT_EQ(g.subspace.eigenvalues, f.subspace.eigenvalues);
    EXPECT_EQ(g.subspace.coordinates, f.subspace.coordinates);
    EXPECT_EQ(g.subspace.reference.values(), f.subspace.reference.values());
    EXPECT_EQ(g.subspace.totalVariance, 0.7);
    EXPECT_EQ(g.record.images, f.record.images);
    EXPECT_EQ(g.record.kept, f.record.kept);
    EXPECT_EQ(g.record.ssim, f.record.ssim);
    EXPECT_EQ(g.record.alignment, "r=0.3125");
}

TEST(SubspaceFile, DamageIsRefusedWithTheReason) {
    const std::string good = files::encodeSubspaceFile(sample());
    EXPECT_TRUE(refused(good.substr(0, good.size() - 9), "truncated"));
    EXPECT_TRUE(refused("PNG" + good, "bad signature"));
    std::string future = good;
    future[8] = 3;
    EXPECT_TRUE(refused(future, "format version 3"));
    std::string flipped = good;
    flipped[good.size() - 20] ^= 0x55;
    EXPECT_TRUE(refused(flipped, "checksum mismatch"));
    EXPECT_TRUE(refused(good + "z", "unexpected bytes"));
}

TEST(SubspaceFile, InconsistentSubspacesAreNotWritten) {
    files::SubspaceFile f = sample();
    f.subspace.basis[1].pop_back();
    EXPECT_THROW(files::encodeSubspaceFile(f), InputError);
    f = sample();
    f.subspace.mean[2] = NAN;
    EXPECT_THROW(files::encodeSubspaceFile(f), InputError);
    f = sample();
    f.record.ssim.pop_back();
    EXPECT_THROW(files::encodeSubspaceFile(f), InputError);
    f = sample();
    f.subspace.coordinates[0].push_back(1.0f);
    EXPECT_THROW(files::encodeSubspaceFile(f), InputError);
}

// The sample with its training set: four canvases, a graph with image 0 at its centre, smooth
// flows.
files::SubspaceFile withTraining() {
    files::SubspaceFile f = sample();
    TrainingSet& t = f.training;
    for (int i = 0; i < 4; ++i) {
        Image c(16, 16, 4);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                for (int k = 0; k < 4; ++k)
                    c.at(x, y, k) = float(0.5 + 0.45 * std::sin(0.3 * x + 0.2 * y + k + i));
        t.canvases.push_back(std::move(c));
    }
    const std::vector<std::vector<double>> d = {
        {0, 1, 1, 1}, {1, 0, 3, 3}, {1, 3, 0, 3}, {1, 3, 3, 0}};
    t.alignment.graph = buildAlignmentGraph(d, 0.1);
    for (int i = 0; i < 4; ++i) {
        Flow b(16, 16), fw(16, 16);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                b.set(x, y, float(0.1 * i * x), float(0.05 * y)),
                    fw.set(x, y, float(-0.1 * i * x), 0.5f);
        t.alignment.backward.push_back(b), t.alignment.forward.push_back(fw);
    }
    t.alignment.ssim = f.record.ssim, t.alignment.kept = f.record.kept;
    return f;
}

TEST(SubspaceFile, TheTrainingSetRoundTripsWithinItsDocumentedPrecision) {
    const files::SubspaceFile f = withTraining();
    const files::SubspaceFile g =
        files::decodeSubspaceFile(files::encodeSubspaceFile(f), "t.subspace");
    ASSERT_EQ(g.training.canvases.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        for (size_t v = 0; v < f.training.canvases[i].values().size(); ++v) {
            const float a = f.training.canvases[i].values()[v],
                        b = g.training.canvases[i].values()[v];
            // 8 bits: colour sRGB-encoded (a step is at most 1/255 of the encoding), alpha linear.
            EXPECT_NEAR(srgbEncodeF(b), srgbEncodeF(a), v % 4 < 3 ? 0.5f / 255 + 1e-5f : 1.0f);
            if (v % 4 == 3) {
                EXPECT_NEAR(b, a, 0.5f / 255 + 1e-6f);
            }
        }
        // Smooth flows survive the reduced grid (here the canvas itself, 16 < 64) exactly enough.
        EXPECT_LT(
            meanEndPointError(g.training.alignment.backward[i], f.training.alignment.backward[i]),
            0.01);
        EXPECT_LT(
            meanEndPointError(g.training.alignment.forward[i], f.training.alignment.forward[i]),
            0.01);
    }
    EXPECT_EQ(g.training.alignment.graph.reference, 0);
    EXPECT_EQ(g.training.alignment.graph.parent, f.training.alignment.graph.parent);
    EXPECT_EQ(g.training.alignment.graph.edge, f.training.alignment.graph.edge);
    EXPECT_EQ(g.training.alignment.kept, f.record.kept);
}

TEST(SubspaceFile, VersionOneFilesAreStillRead) {
    std::string v1 = files::encodeSubspaceFile(sample());
    v1[8] = 1;
    const uint32_t crc =
        uint32_t(crc32(0, reinterpret_cast<const Bytef*>(v1.data()), uInt(v1.size() - 4)));
    for (int b = 0; b < 4; ++b) v1[v1.size() - 4 + size_t(b)] = char((crc >> (8 * b)) & 0xff);
    const files::SubspaceFile g = files::decodeSubspaceFile(v1, "old.subspace");
    EXPECT_TRUE(g.training.empty());
    EXPECT_EQ(g.subspace.mean, sample().subspace.mean);
}

TEST(SubspaceFile, ATrainingSetThatDisagreesIsRefused) {
    files::SubspaceFile f = withTraining();
    f.training.canvases.pop_back();
    EXPECT_THROW(files::encodeSubspaceFile(f), InputError);
    f = withTraining();
    f.record.reference = 1;  // the graph says 0
    EXPECT_TRUE(refused(files::encodeSubspaceFile(f), "does not give the recorded reference"));
    f = withTraining();
    f.training.alignment.backward[2] = Flow(8, 8);
    EXPECT_THROW(files::encodeSubspaceFile(f), InputError);
    const std::string good = files::encodeSubspaceFile(withTraining());
    EXPECT_TRUE(refused(good.substr(0, good.size() - 40), "truncated"));
}

}  // namespace
}  // namespace appear
