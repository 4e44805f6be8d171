// A set of looks baked as `appear ocio bake|config` writes it: which files, and what stock OCIO
// makes of them.
#include <appear/ocio/BakeLooks.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/manifold/reduce.h>
#include <appear/ocio/Config.h>
#include "fixtures/synthetic.h"

namespace appear::ocio {
namespace {

namespace fs = std::filesystem;

ConstManifoldTransformRcPtr look(ManifoldStyle style, const std::string& src,
                                 const std::string& className) {
    Manifold m = test::syntheticManifold(SyntheticShape::Sine, 1, ReductionMethod::Mds, 2);
    m.info().className = className;
    auto t = ManifoldTransform::Create();
    t->setManifold(m);
    t->setStyle(style);
    t->setSrc(src.c_str());
    return t;
}

std::vector<std::string> names(const BakedLookSet& s) {
    std::vector<std::string> out;
    for (const BakedFile& f : s.files) out.push_back(f.name);
    return out;
}

LookSetOptions small() {
    LookSetOptions o;
    o.bake.size = 9;
    o.bake.shaper = ShaperForStops(4);
    o.bake.nthreads = 2;
    return o;
}

TEST(BakeLookSet, WritesEachLooksFilesAndAConfigThatNamesThem) {
    const BakedLookSet s = BakeLookSet({look(MANIFOLD_STYLE_PROJECT, "x/sine.cmf", "sine"),
                                        look(MANIFOLD_STYLE_ENCODE, "y/wave.cmf", "")},
                                       small());
    // A colour look: CLF and .cube; an encode look: its CLF and the decode CLF, no .cube (a .cube
    // cannot hold coordinates); the class name names a look, else the file's stem.
    EXPECT_EQ(names(s),
              (std::vector<std::string>{"sine_project.clf", "sine_project.cube", "wave_encode.clf",
                                        "wave_decode.clf", "config.ocio"}));
    ASSERT_EQ(s.looks.size(), 2u);
    EXPECT_EQ(s.looks[1].src, "y/wave.cmf");
    EXPECT_EQ(s.looks[1].style, "encode");
    // Stock OCIO reads the config from a folder holding the files.
    const fs::path dir =
        fs::temp_directory_path() / ("bake_looks_test." + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const BakedFile& f : s.files) std::ofstream(dir / f.name) << f.bytes;
    auto cfg = OCIO::Config::CreateFromFile((dir / "config.ocio").string().c_str());
    EXPECT_NO_THROW(cfg->validate());
    EXPECT_NE(cfg->getLook("sine_project"), nullptr);
    EXPECT_NO_THROW(cfg->getProcessor(kLinearSpace, "sine_project"));
    fs::remove_all(dir);
}

TEST(BakeLookSet, ADecodeLookIsTheInverseOfTheEncodeLookAndTheShaperFollowsTheStops) {
    const BakedLookSet decode =
        BakeLookSet({look(MANIFOLD_STYLE_DECODE, "s.cmf", "sine")}, small());
    const BakedLookSet encode =
        BakeLookSet({look(MANIFOLD_STYLE_ENCODE, "s.cmf", "sine")}, small());
    EXPECT_EQ(names(decode), names(encode));
    EXPECT_EQ(decode.files[0].bytes, encode.files[0].bytes);
    EXPECT_DOUBLE_EQ(ShaperForStops(0).sdrFraction, 1.0);
    EXPECT_DOUBLE_EQ(ShaperForStops(4).sdrFraction, 0.85);
    LookSetOptions bad = small();
    bad.bake.size = 1000;
    EXPECT_THROW(BakeLookSet({look(MANIFOLD_STYLE_PROJECT, "s.cmf", "sine")}, bad),
                 OCIO::Exception);
}

}  // namespace
}  // namespace appear::ocio
