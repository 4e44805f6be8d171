// Colour strokes as JSON polylines (appear subspace edit --strokes F.json).
#include <appear/files/strokes_json.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/color/srgb.h>
#include <appear/util/error.h>

namespace appear {
namespace {

std::string refusal(const std::string& text) {
    try {
        (void)files::parseStrokesJson(text, "s.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(StrokesJson, ReadsColoursWidthsOpacityAndPoints) {
    const auto s = files::parseStrokesJson(R"({"strokes": [
        {"colour": "#ff8000", "width": 12, "points": [[40, 60], [80, 64.5]]},
        {"colour": [0.2, 0.6, 0.2], "width": 6, "opacity": 0.8, "points": [[30, 90]]}]})",
                                           "s.json");
    ASSERT_EQ(s.size(), 2u);
    EXPECT_FLOAT_EQ(s[0].rgba[0], 1.0f);
    EXPECT_NEAR(s[0].rgba[1], srgbDecode(128.0 / 255), 1e-6);  // linear, decoded from sRGB
    EXPECT_FLOAT_EQ(s[0].rgba[2], 0.0f);
    EXPECT_FLOAT_EQ(s[0].rgba[3], 1.0f);
    EXPECT_EQ(s[0].width, 12);
    EXPECT_EQ(s[0].points.size(), 2u);
    EXPECT_EQ(s[0].points[1].y, 64.5);
    EXPECT_NEAR(s[1].rgba[1], srgbDecode(0.6), 1e-6);
    EXPECT_FLOAT_EQ(s[1].rgba[3], 0.8f);
    // Painted, the first stroke covers its line and leaves the rest transparent.
    const Image img = paintStrokes(100, 100, s);
    EXPECT_FLOAT_EQ(img.at(60, 62, 3), 1.0f);
    EXPECT_FLOAT_EQ(img.at(5, 5, 3), 0.0f);
}

TEST(StrokesJson, EveryMistakeIsNamedWithTheFileAndTheStroke) {
    EXPECT_NE(refusal("{").find("s.json: not JSON"), std::string::npos);
    EXPECT_NE(refusal("[]").find("expected {\"strokes\""), std::string::npos);
    EXPECT_NE(refusal(R"({"strokes": []})").find("no strokes"), std::string::npos);
    const std::string one =
        R"({"strokes": [{"colour": "#ff8000", "width": 3, "points": [[1, 2]]}, )";
    EXPECT_NE(refusal(one + R"({"colour": "#ff80", "width": 3, "points": [[1, 2]]}]})")
                  .find("stroke 2: \"colour\""),
              std::string::npos);
    EXPECT_NE(refusal(one + R"({"colour": [1, 2, 0], "width": 3, "points": [[1, 2]]}]})")
                  .find("stroke 2: \"colour\""),
              std::string::npos);
    EXPECT_NE(refusal(one + R"({"colour": "#zz8000", "width": 3, "points": [[1, 2]]}]})")
                  .find("\"colour\""),
              std::string::npos);
    EXPECT_NE(refusal(one + R"({"colour": "#ff8000", "width": 0, "points": [[1, 2]]}]})")
                  .find("\"width\""),
              std::string::npos);
    EXPECT_NE(refusal(one + R"({"colour": "#ff8000", "points": [[1, 2]]}]})").find("\"width\""),
              std::string::npos);
    EXPECT_NE(
        refusal(one + R"({"colour": "#ff8000", "width": 3, "opacity": 2, "points": [[1, 2]]}]})")
            .find("\"opacity\""),
        std::string::npos);
    EXPECT_NE(
        refusal(one + R"({"colour": "#ff8000", "width": 3, "points": []}]})").find("\"points\""),
        std::string::npos);
    EXPECT_NE(
        refusal(one + R"({"colour": "#ff8000", "width": 3, "points": [[1]]}]})").find("[x, y]"),
        std::string::npos);
    EXPECT_NE(refusal(one + R"({"colour": "#ff8000", "width": 3, "points": [["a", 2]]}]})")
                  .find("[x, y]"),
              std::string::npos);
    EXPECT_NE(refusal(one + R"(7]})").find("stroke 2 is not an object"), std::string::npos);
    EXPECT_THROW(files::readStrokesJson("/nonexistent/strokes.json"), InputError);
}

}  // namespace
}  // namespace appear
