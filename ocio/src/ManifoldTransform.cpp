#include <appear/ocio/ManifoldTransform.h>

#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include <appear/util/error.h>

namespace appear::ocio {
namespace {

const char* kStyleNames[] = {"project", "encode", "decode", "shift"};

// FNV-1a over the manifold's stored values: two manifolds share a cache id only if they give
// the same output.
uint64_t fingerprint(const Manifold& m) {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* p, size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    const int header[4] = {int(m.space()), m.dim(), m.width(), m.height()};
    mix(header, sizeof header);
    for (const Rgb& c : m.nodes()) mix(&c, sizeof c);
    for (double d : m.density()) mix(&d, sizeof d);
    return h;
}

}  // namespace

const char* ManifoldStyleToString(ManifoldStyle style) {
    const int i = int(style);
    return i >= 0 && i < 4 ? kStyleNames[i] : "unknown";
}

ManifoldStyle ManifoldStyleFromString(const char* name) {
    const std::string s = name ? name : "";
    for (int i = 0; i < 4; ++i)
        if (s == kStyleNames[i]) return ManifoldStyle(i);
    throw OCIO::Exception(
        ("Unknown manifold style '" + s + "' (expected project, encode, decode or shift)").c_str());
}

ManifoldTransformRcPtr ManifoldTransform::Create() {
    return ManifoldTransformRcPtr(new ManifoldTransform());
}

ManifoldTransformRcPtr ManifoldTransform::createEditableCopy() const {
    return ManifoldTransformRcPtr(new ManifoldTransform(*this));
}

LookParams ManifoldTransform::resolvedParams() const {
    LookParams p;
    const bool inverse = m_direction == OCIO::TRANSFORM_DIR_INVERSE;
    switch (m_style) {
        case MANIFOLD_STYLE_PROJECT:
            p.style = LookStyle::Project;
            break;
        case MANIFOLD_STYLE_ENCODE:
            p.style = inverse ? LookStyle::Decode : LookStyle::Encode;
            break;
        case MANIFOLD_STYLE_DECODE:
            p.style = inverse ? LookStyle::Encode : LookStyle::Decode;
            break;
        case MANIFOLD_STYLE_SHIFT:
            p.style = LookStyle::Shift;
            break;
    }
    p.strength = m_strength;
    p.keepLightness = m_keepLightness;
    p.radius = m_radius;
    p.softness = m_softness;
    const double sign = inverse && m_style == MANIFOLD_STYLE_SHIFT ? -1.0 : 1.0;
    p.shift[0] = sign * m_shift[0], p.shift[1] = sign * m_shift[1];
    return p;
}

void ManifoldTransform::validate() const {
    const std::string who =
        "ManifoldTransform" + (m_src.empty() ? std::string() : " (" + m_src + ")");
    if (m_manifold.empty()) throw OCIO::Exception((who + ": no manifold set").c_str());
    if (m_direction != OCIO::TRANSFORM_DIR_FORWARD && m_direction != OCIO::TRANSFORM_DIR_INVERSE)
        throw OCIO::Exception((who + ": the direction must be forward or inverse").c_str());
    if (int(m_style) < 0 || int(m_style) > 3)
        throw OCIO::Exception((who + ": unknown style").c_str());
    if (m_style == MANIFOLD_STYLE_PROJECT && m_direction == OCIO::TRANSFORM_DIR_INVERSE)
        throw OCIO::Exception(
            (who + ": PROJECT has no inverse (many colours project to one)").c_str());
    try {
        resolvedParams().validate(m_manifold.dim());
    } catch (const InputError& e) {
        throw OCIO::Exception((who + ": " + e.what()).c_str());
    }
}

std::string ManifoldTransform::getCacheID() const {
    // Every parameter at max_digits10, so two looks share an id only when their doubles are
    // equal (a cache keyed by it must never mix up 0.7 and 0.7000001).
    std::ostringstream os;
    os << std::setprecision(std::numeric_limits<double>::max_digits10);
    os << "appear.manifold:" << std::hex << fingerprint(m_manifold) << std::dec << ":"
       << ManifoldStyleToString(m_style) << ":"
       << (m_direction == OCIO::TRANSFORM_DIR_INVERSE ? "inv" : "fwd") << ":s" << m_strength << ":k"
       << m_keepLightness << ":r" << m_radius << ":ts" << m_softness << ":dt" << m_shift[0] << ","
       << m_shift[1];
    return os.str();
}

ConstManifoldProcessorRcPtr ManifoldTransform::getProcessor(ManifoldProcessorQuality quality,
                                                            int tableSize) const {
    validate();
    try {
        return std::make_shared<const ManifoldProcessor>(*this, quality, tableSize);
    } catch (const InputError& e) {
        throw OCIO::Exception(e.what());
    }
}

std::ostream& operator<<(std::ostream& os, const ManifoldTransform& t) {
    const Manifold& m = t.getManifold();
    os << "<ManifoldTransform direction=" << OCIO::TransformDirectionToString(t.getDirection())
       << ", style=" << ManifoldStyleToString(t.getStyle());
    if (!m.empty())
        os << ", manifold=" << (m.info().className.empty() ? "?" : m.info().className) << " "
           << toString(m.info().method) << " " << m.dim() << "D " << m.width() << "x" << m.height();
    if (*t.getSrc()) os << ", src=" << t.getSrc();
    double dt[2];
    t.getShift(dt);
    os << ", strength=" << t.getStrength()
       << ", keepLightness=" << (t.getKeepLightness() ? "true" : "false")
       << ", radius=" << t.getRadius() << ", softness=" << t.getSoftness() << ", shift=" << dt[0]
       << " " << dt[1] << ">";
    return os;
}

}  // namespace appear::ocio
