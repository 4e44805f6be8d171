#include <gtest/gtest.h>

#include <cmath>

#include <appear/files/subspace_file.h>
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
        return std::string(e.what()).find(reason) != std::string::npos && std::string(e.what()).find("x.subspace") == 0;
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
    future[8] = 2;
    EXPECT_TRUE(refused(future, "format version 2"));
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

}  // namespace
}  // namespace appear
