#pragma once

// Messages and report text in core, which does not depend on a formatting library: the parts
// written one after another as a stream writes them (numbers with 6 significant digits, as %g).

#include <sstream>
#include <string>

namespace appear {

template <class... Parts>
std::string concat(const Parts&... parts) {
    std::ostringstream s;
    (s << ... << parts);
    return s.str();
}

// x with `digits` significant digits, as %.<digits>g.
inline std::string significant(double x, int digits) {
    std::ostringstream s;
    s.precision(digits);
    s << x;
    return s.str();
}

}  // namespace appear
