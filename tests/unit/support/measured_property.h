#pragma once

// A value a test measured, recorded in its --gtest_output (JSON or XML) for scripts/report to
// show: 3 significant digits (RecordProperty of a double would go through std::to_string,
// which prints 1e-9 as 0.000000).

#include <cstdio>

#include <gtest/gtest.h>

namespace appear {

inline void recordMeasured(const char* key, double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    ::testing::Test::RecordProperty(key, text);
}

}  // namespace appear
