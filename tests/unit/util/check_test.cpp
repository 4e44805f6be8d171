#include <appear/util/check.h>

#include <gtest/gtest.h>

namespace appear {
namespace {

TEST(Check, PassingChecksDoNothing) {
    EXPECT_NO_THROW(APPEAR_CHECK(1 + 1 == 2));
    EXPECT_NO_THROW(APPEAR_CHECK_LT(1, 2));
    EXPECT_NO_THROW(APPEAR_CHECK_EQ(3, 3));
}

TEST(Check, FailureNamesExpressionAndBothValues) {
    const int width = 7, limit = 5;
    try {
        APPEAR_CHECK_LE(width, limit);
        FAIL() << "APPEAR_CHECK_LE did not throw";
    } catch (const InvariantError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("width <= limit"), std::string::npos) << msg;
        EXPECT_NE(msg.find("7"), std::string::npos) << msg;
        EXPECT_NE(msg.find("5"), std::string::npos) << msg;
        EXPECT_NE(msg.find("check_test.cpp"), std::string::npos) << msg;
    }
}

TEST(Check, InputErrorIsNotAnInvariantError) {
    // Hosts report the two differently: bad input to the user, invariants as bugs.
    try {
        throw InputError("file x.png: truncated");
    } catch (const InvariantError&) {
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "file x.png: truncated");
    }
}

}  // namespace
}  // namespace appear
