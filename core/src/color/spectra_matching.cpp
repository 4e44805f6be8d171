// spectraMatching on its own: std::regex's inlined state trips GCC 12's -Wmaybe-uninitialized in
// optimised sanitizer builds (a false positive inside libstdc++'s std::function), so this file
// alone is built without that warning (core/CMakeLists.txt).

#include <appear/color/spectral.h>

#include <regex>

#include <appear/util/error.h>

namespace appear {

SpectralSet spectraMatching(const SpectralSet& all, const std::string& pattern) {
    if (pattern.empty()) return all;
    std::regex want;
    try {
        want = std::regex(pattern, std::regex::icase | std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
        throw InputError("label pattern '" + pattern + "': not a regular expression (" + e.what() +
                         ")");
    }
    SpectralSet out;
    out.start = all.start, out.step = all.step, out.count = all.count;
    for (size_t i = 0; i < all.spectra.size(); ++i)
        if (i < all.labels.size() && std::regex_search(all.labels[i], want))
            out.spectra.push_back(all.spectra[i]), out.labels.push_back(all.labels[i]);
    return out;
}

}  // namespace appear
