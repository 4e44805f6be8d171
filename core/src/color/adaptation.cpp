#include <appear/color/adaptation.h>

#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include <appear/util/error.h>

namespace appear {

namespace {

Mat3 coneMatrix(AdaptationMethod method) {
    Mat3 m;
    switch (method) {
        case AdaptationMethod::XyzScaling:
            m.setIdentity();
            break;
        case AdaptationMethod::VonKries:
            m << 0.40024, 0.70760, -0.08081, -0.22630, 1.16532, 0.04570, 0.0, 0.0, 0.91822;
            break;
        case AdaptationMethod::Bradford:
            m << 0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296;
            break;
    }
    return m;
}

void requirePositive(const Eigen::Vector3d& v, const char* which, const Xyz& w) {
    for (int i = 0; i < 3; ++i) {
        if (!(v[i] > 0.0) || !std::isfinite(v[i])) {
            std::ostringstream os;
            os << "chromatic adaptation: the " << which << " white " << w
               << " has a non-positive cone response";
            throw InputError(os.str());
        }
    }
}

}  // namespace

Mat3 adaptationMatrix(AdaptationMethod method, const Xyz& srcWhite, const Xyz& dstWhite) {
    const Mat3 m = coneMatrix(method);
    const Eigen::Vector3d src = m * Eigen::Vector3d(srcWhite.x, srcWhite.y, srcWhite.z);
    const Eigen::Vector3d dst = m * Eigen::Vector3d(dstWhite.x, dstWhite.y, dstWhite.z);
    requirePositive(src, "source", srcWhite);
    requirePositive(dst, "destination", dstWhite);
    const Eigen::Vector3d scale = dst.cwiseQuotient(src);
    return m.inverse() * scale.asDiagonal() * m;
}

Xyz adapt(const Xyz& c, AdaptationMethod method, const Xyz& srcWhite, const Xyz& dstWhite) {
    const Eigen::Vector3d v =
        adaptationMatrix(method, srcWhite, dstWhite) * Eigen::Vector3d(c.x, c.y, c.z);
    return {v.x(), v.y(), v.z()};
}

Rgb vonKriesRgb(const Rgb& c, const Rgb& src, const Rgb& dst) {
    if (!(src.r > 0.0 && src.g > 0.0 && src.b > 0.0) || !std::isfinite(src.r + src.g + src.b)) {
        std::ostringstream os;
        os << "von Kries correction: the source illuminant " << src
           << " must have three positive, finite channels";
        throw InputError(os.str());
    }
    return {c.r * dst.r / src.r, c.g * dst.g / src.g, c.b * dst.b / src.b};
}

}  // namespace appear

#include <appear/util/parallel.h>

namespace appear {

void vonKriesRgbImage(ConstImageView src, ImageView dst, const Rgb& srcIll, const Rgb& dstIll,
                      int nthreads) {
    requireChannels(src, 3, "von Kries correction");
    requireChannels(dst, 3, "von Kries correction");
    requireSameSize(src, dst, "von Kries correction");
    const Rgb unit = vonKriesRgb({1, 1, 1}, srcIll, dstIll);  // validates the illuminant
    const float gain[3] = {float(unit.r), float(unit.g), float(unit.b)};
    const int extra = std::min(src.channels, dst.channels);
    parallelFor(
        0, src.height,
        [&](int64_t y) {
            for (int x = 0; x < src.width; ++x) {
                const float* s = src.pixel(x, int(y));
                float* d = dst.pixel(x, int(y));
                for (int c = 3; c < extra; ++c) d[c] = s[c];
                for (int c = 0; c < 3; ++c) d[c] = s[c] * gain[c];
            }
        },
        nthreads);
}

}  // namespace appear
