#include <appear/files/cmf_format.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <appear/files/histogram_file.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

Manifold sample(int dim, ReductionMethod method = ReductionMethod::Som) {
    Histogram3 h(SourceSpace::Lab, 16);
    for (const auto& s : syntheticColours(SyntheticShape::Helix, 5000, true, 2))
        h.add(toSourceSpace(SourceSpace::Lab, s.rgb));
    ReductionParams p;
    p.method = method;
    p.dim = dim;
    p.som.steps1D = p.som.steps2D = 200;
    DensityParams dp;
    dp.keepFraction = 1;
    Manifold m = reduce(compactColors(h, dp), p);
    m.info().className = "helix \"test\" ünïcode";
    m.info().provenance.push_back("unit test");
    return m;
}

TEST(CmfFormat, RoundTripsBitForBitAndStaysSmall) {
    for (int dim : {1, 2})
        for (ReductionMethod method :
             {ReductionMethod::Pca, ReductionMethod::Mds, ReductionMethod::Som}) {
            const Manifold m = sample(dim, method);
            const std::string bytes = files::encodeCmf(m);
            const Manifold back = files::decodeCmf(bytes);
            EXPECT_TRUE(back == m) << dim << "D " << toString(method);
            EXPECT_EQ(files::encodeCmf(back), bytes);
            // Hundreds of bytes to a few KB (a 32x32 patch of 16-bit values is 8 KB raw).
            EXPECT_LT(bytes.size(), dim == 1 ? 2000u : 8000u) << dim << "D " << toString(method);
        }
}

TEST(CmfFormat, EveryTruncationAndEverySingleByteFlipIsRejectedWithAMessage) {
    const std::string bytes = files::encodeCmf(sample(1));
    for (size_t n = 0; n < bytes.size(); ++n)
        EXPECT_THROW(files::decodeCmf(bytes.substr(0, n), "t.cmf"), InputError)
            << "truncated at " << n;
    for (size_t i = 0; i < bytes.size(); ++i) {
        std::string bad = bytes;
        bad[i] = char(bad[i] ^ 0x20);
        try {
            files::decodeCmf(bad, "t.cmf");
            ADD_FAILURE() << "accepted a flip at byte " << i;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("t.cmf: ", 0), 0u) << e.what();
        }
    }
    EXPECT_THROW(files::decodeCmf(bytes + "x", "t.cmf"), InputError);
}

TEST(CmfFormat, NamesTheProblem) {
    auto message = [](const std::string& bytes) {
        try {
            files::decodeCmf(bytes, "m.cmf");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("GIMP Palette\n").find("bad signature"), std::string::npos);
    std::string v2 = files::encodeCmf(sample(1));
    v2[8] = 2;
    EXPECT_NE(message(v2).find("version 2 is not supported"), std::string::npos);
}

TEST(CmfFormat, FilesAreWrittenAtomicallyAndReadersCheckThePath) {
    const auto dir = std::filesystem::temp_directory_path() / "appear_cmf_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "m.cmf").string();
    const Manifold m = sample(2);
    files::writeCmf(path, m);
    EXPECT_TRUE(files::readCmf(path) == m);
    EXPECT_THROW(files::readCmf((dir / "missing.cmf").string()), InputError);
    EXPECT_THROW(files::readCmf(dir.string()), InputError);
    EXPECT_THROW(files::writeCmf((dir / "no" / "m.cmf").string(), m), InputError);
    std::filesystem::remove_all(dir);
}

TEST(HistogramFile, RoundTripsExactlyAndRejectsMalformed) {
    files::HistogramFile f;
    f.histogram = Histogram3(SourceSpace::SrgbEncoded, 16);
    Rng rng(4);
    for (int i = 0; i < 10000; ++i)
        f.histogram.add({rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()},
                        0.1 + rng.uniformDouble());
    f.histogram.add({2, 0, 0});
    f.inputs = {"a.png", "b.png"};
    f.images = 2;
    f.settings = "space=srgb bins=16";
    const files::HistogramFile back = files::decodeHistogram(files::encodeHistogram(f));
    EXPECT_EQ(back.histogram.weights(), f.histogram.weights());
    EXPECT_EQ(back.histogram.sums(), f.histogram.sums());
    EXPECT_EQ(back.histogram.outOfRangeWeight(), f.histogram.outOfRangeWeight());
    EXPECT_EQ(back.inputs, f.inputs);
    EXPECT_EQ(back.settings, f.settings);
    for (const char* bad :
         {"", "{}", "[1,2]", "{\"format\":\"appear-histogram\",\"version\":9}",
          "{\"format\":\"appear-histogram\",\"version\":1,\"space\":\"lab\",\"bins\":7}",
          "{\"format\":\"appear-histogram\",\"version\":1,\"space\":\"lab\",\"bins\":16,\"out_of_"
          "range\":0,"
          "\"images\":1,\"settings\":\"\",\"inputs\":[],\"cells\":[[99999,1,0,0,0]]}",
          "{\"format\":\"appear-histogram\",\"version\":1,\"space\":\"lab\",\"bins\":16,\"out_of_"
          "range\":0,"
          "\"images\":1,\"settings\":\"\",\"inputs\":[],\"cells\":[[1,-1,0,0,0]]}"})
        EXPECT_THROW(files::decodeHistogram(bad, "h.cmh"), InputError) << bad;
}

}  // namespace
}  // namespace appear
