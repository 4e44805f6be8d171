#include <appear/util/check.h>

namespace appear::detail {

void failCheck(const char* file, int line, const std::string& what) {
    std::ostringstream os;
    os << "internal check failed at " << file << ":" << line << ": " << what;
    throw InvariantError(os.str());
}

}  // namespace appear::detail
