#include <appear/image/bilateral.h>

#include <cmath>
#include <sstream>

#include <appear/util/check.h>
#include <appear/util/error.h>

#include "bilateral_internal.h"

namespace appear {

void BilateralParams::validate() const {
    if (!(sigmaSpatial > 0) || !std::isfinite(sigmaSpatial))
        throw InputError("bilateral filter: sigmaSpatial must be > 0 pixels, got " +
                         std::to_string(sigmaSpatial));
    if (!(sigmaRange > 0) || !std::isfinite(sigmaRange))
        throw InputError("bilateral filter: sigmaRange must be > 0, got " +
                         std::to_string(sigmaRange));
    if (!(truncate >= 0.5 && truncate <= 6.0))
        throw InputError("bilateral filter: truncate must be in [0.5, 6], got " +
                         std::to_string(truncate));
}

std::string BilateralParams::toString() const {
    std::ostringstream os;
    os << "bilateral(sigmaSpatial=" << sigmaSpatial << " px, sigmaRange=" << sigmaRange
       << ", method=" << (method == BilateralMethod::Exact ? "exact" : "lattice");
    if (method == BilateralMethod::Exact) os << ", truncate=" << truncate;
    os << ")";
    return os.str();
}

void bilateralFilter(ConstImageView src, ConstImageView guide, ImageView dst,
                     const BilateralParams& params, int nthreads) {
    params.validate();
    requireChannels(src, 1, "bilateral filter (source)");
    requireChannels(guide, 1, "bilateral filter (guide)");
    requireSameSize(src, guide, "bilateral filter (source vs guide)");
    requireSameSize(src, dst, "bilateral filter (source vs destination)");
    APPEAR_CHECK_EQ(dst.channels, src.channels);  // the caller sizes the destination
    APPEAR_CHECK(dst.data != src.data);           // no in-place filtering
    if (params.method == BilateralMethod::Exact)
        detail::bilateralExact(src, guide, dst, params, nthreads);
    else
        detail::bilateralLattice(src, guide, dst, params, nthreads);
}

Image bilateralFilter(ConstImageView src, const BilateralParams& params, int nthreads) {
    Image out(src.width, src.height, std::max(1, src.channels));
    bilateralFilter(src, src, out, params, nthreads);
    return out;
}

}  // namespace appear
