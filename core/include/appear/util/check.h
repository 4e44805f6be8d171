#pragma once

// CHECK-style assertions for broken invariants (pbrt style). They stay on in release builds,
// print both values on failure and throw appear::InvariantError; library code never aborts.
// Bad user input is reported with appear::InputError instead.

#include <sstream>
#include <string>

#include <appear/util/error.h>

namespace appear::detail {

[[noreturn]] void failCheck(const char* file, int line, const std::string& what);

template <class A, class B>
[[noreturn]] void failCheckOp(const char* file, int line, const char* expr, const A& a,
                              const B& b) {
    std::ostringstream os;
    os << expr << " with values " << a << " and " << b;
    failCheck(file, line, os.str());
}

}  // namespace appear::detail

#define APPEAR_CHECK(cond)                                                   \
    do {                                                                     \
        if (!(cond)) ::appear::detail::failCheck(__FILE__, __LINE__, #cond); \
    } while (false)

#define APPEAR_CHECK_OP_(a, b, op)                                                                \
    do {                                                                                          \
        const auto& appear_check_a_ = (a);                                                        \
        const auto& appear_check_b_ = (b);                                                        \
        if (!(appear_check_a_ op appear_check_b_))                                                \
            ::appear::detail::failCheckOp(__FILE__, __LINE__, #a " " #op " " #b, appear_check_a_, \
                                          appear_check_b_);                                       \
    } while (false)

#define APPEAR_CHECK_EQ(a, b) APPEAR_CHECK_OP_(a, b, ==)
#define APPEAR_CHECK_NE(a, b) APPEAR_CHECK_OP_(a, b, !=)
#define APPEAR_CHECK_LT(a, b) APPEAR_CHECK_OP_(a, b, <)
#define APPEAR_CHECK_LE(a, b) APPEAR_CHECK_OP_(a, b, <=)
#define APPEAR_CHECK_GT(a, b) APPEAR_CHECK_OP_(a, b, >)
#define APPEAR_CHECK_GE(a, b) APPEAR_CHECK_OP_(a, b, >=)
