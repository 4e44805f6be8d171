// plugins/oiio image I/O on real sample files, checked against the real oiiotool and idiff.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sample_files.h"

#include <appear/color/srgb.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::oiio {
namespace {

namespace fs = std::filesystem;

class OiioIo : public ::testing::Test {
  protected:
    std::string path(const std::string& name) const { return (m_dir / name).string(); }
    static int sh(const std::string& cmd) {
        return std::system((cmd + " >/dev/null 2>&1").c_str());
    }
    test::ScratchFolder m_scratch{"appear-io"};
    const fs::path& m_dir = m_scratch.path();
};

TEST_F(OiioIo, RgbaPhotoKeepsStraightAlphaAndRoundTripsBitExact) {
    NEED_SAMPLE(banana, "banana.png");
    const LoadedImage img = readImage(banana);
    ASSERT_TRUE(img.hasAlpha);
    ASSERT_EQ(img.image.channels(), 4);
    EXPECT_TRUE(img.decodedFromSrgb);
    bool transparent = false, opaque = false;
    for (int y = 0; y < img.image.height(); ++y)
        for (int x = 0; x < img.image.width(); ++x) {
            transparent |= img.image.at(x, y, 3) == 0.0f;
            opaque |= img.image.at(x, y, 3) == 1.0f;
        }
    EXPECT_TRUE(transparent && opaque) << "a cut-out photo has both";
    // Decoding to linear float and encoding back must reproduce every 8-bit value, alpha too:
    // the real idiff compares the two files with zero tolerance.
    writeImage(path("banana.png"), img.image);
    EXPECT_EQ(
        sh("idiff -fail 0 -failpercent 0 -warn 0 '" + banana + "' '" + path("banana.png") + "'"),
        0);
}

TEST_F(OiioIo, ColourInterpretationDefaultsAndOverrides) {
    NEED_SAMPLE(apple, "apple.jpg");
    const LoadedImage srgb = readImage(apple);
    ReadOptions raw;
    raw.encoding = ColorEncoding::Linear;
    const LoadedImage lin = readImage(apple, raw);
    EXPECT_FALSE(lin.decodedFromSrgb);
    EXPECT_FALSE(srgb.hasAlpha);
    const float v = lin.image.at(10, 10, 1);
    EXPECT_NEAR(srgb.image.at(10, 10, 1), srgbDecode(double(v)), 1e-6);
    // EXR stays linear both ways: write, read back, same floats (half precision).
    writeImage(path("apple.exr"), srgb.image);
    const LoadedImage back = readImage(path("apple.exr"));
    EXPECT_FALSE(back.decodedFromSrgb);
    EXPECT_EQ(back.storedType, "half");
    EXPECT_NEAR(back.image.at(10, 10, 1), srgb.image.at(10, 10, 1), 1e-3);
}

TEST_F(OiioIo, FloatOutputMatchesOiiotoolStatistics) {
    NEED_SAMPLE(apple, "apple.jpg");
    const LoadedImage img = readImage(apple);
    writeImage(path("apple.tif"), img.image, {ColorEncoding::Linear, "float", ""});
    // oiiotool's own sRGB -> linear conversion of the JPEG must agree with ours.
    ASSERT_EQ(sh("oiiotool '" + apple + "' --colorconvert sRGB linear -d float -o '" +
                 path("ref.tif") + "'"),
              0);
    EXPECT_EQ(sh("idiff -fail 0.0005 -failpercent 0 '" + path("ref.tif") + "' '" +
                 path("apple.tif") + "'"),
              0);
}

TEST_F(OiioIo, SixteenBitAndGreyFiles) {
    Image grey(5, 4, 1, 0.25f);
    writeImage(path("g.png"), grey);
    const LoadedImage back = readImage(path("g.png"));
    EXPECT_EQ(back.image.channels(), 3) << "grey is read as RGB";
    EXPECT_NEAR(back.image.at(2, 2, 0), 0.25f, 0.003f);
    Image rgb(7, 3, 3, 0.5f);
    writeImage(path("c.tif"), rgb);
    const LoadedImage t = readImage(path("c.tif"));
    EXPECT_EQ(t.storedType, "uint16");
    EXPECT_NEAR(t.image.at(1, 1, 2), 0.5f, 1e-4f);
}

TEST_F(OiioIo, WritesAreAtomicAndNeverPartial) {
    Image img(16, 16, 3, 0.5f);
    writeImage(path("x.png"), img);
    const auto size = fs::file_size(path("x.png"));
    img.at(0, 0, 0) = NAN;
    EXPECT_THROW(writeImage(path("x.png"), img), InputError);
    EXPECT_EQ(fs::file_size(path("x.png")), size) << "the old file is untouched";
    for (const auto& e : fs::directory_iterator(m_dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    EXPECT_THROW(writeImage(path("nope/x.png"), Image(2, 2, 3)), InputError);
    EXPECT_THROW(writeImage(path("x.png"), Image()), InputError);
}

TEST_F(OiioIo, ErrorsNameTheFile) {
    try {
        readImage(path("absent.png"));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path("absent.png")), std::string::npos);
    }
    std::ofstream(path("bad.exr")) << "garbage";
    EXPECT_THROW(readImage(path("bad.exr")), InputError);
    EXPECT_THROW(parseColorEncoding("rec2020", "--encoding"), InputError);
}

}  // namespace
}  // namespace appear::oiio
