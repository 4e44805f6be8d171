#pragma once

// A colour-manifold transform in OpenColorIO's own style: Create(), shared-pointer typedefs,
// get/set pairs, validate() throwing OCIO::Exception, a direction, a cache id and operator<<.
// OpenColorIO has no plugin API, so a pipeline gets it either through this class's processor
// (direct, exact) or through the files bake.h writes (stock OCIO, tabulated).

#include <iosfwd>
#include <memory>
#include <string>

#include <OpenColorIO/OpenColorIO.h>

#include <appear/manifold/look.h>
#include <appear/manifold/look_table.h>
#include <appear/manifold/manifold.h>

namespace appear::ocio {

namespace OCIO = OCIO_NAMESPACE;

enum ManifoldStyle {
    MANIFOLD_STYLE_PROJECT = 0,  // pull toward the nearest manifold colour
    MANIFOLD_STYLE_ENCODE,       // colour -> (t, offsets); its inverse is DECODE
    MANIFOLD_STYLE_DECODE,       // (t, offsets) -> colour
    MANIFOLD_STYLE_SHIFT,        // move along the manifold by delta t; inverse: shift back
};
const char* ManifoldStyleToString(ManifoldStyle style);
// Throws OCIO::Exception for an unknown name (lists the valid ones).
ManifoldStyle ManifoldStyleFromString(const char* name);

// EXACT evaluates the look per pixel (the reference); TABLE tabulates it once (tableSize^3 with
// the HDR shaper, as a bake does) and interpolates, for bulk work: docs/ocio.md has the
// accuracy and speed of both.
enum ManifoldProcessorQuality {
    MANIFOLD_PROCESSOR_EXACT = 0,
    MANIFOLD_PROCESSOR_TABLE,
};

class ManifoldTransform;
using ManifoldTransformRcPtr = std::shared_ptr<ManifoldTransform>;
using ConstManifoldTransformRcPtr = std::shared_ptr<const ManifoldTransform>;
class ManifoldProcessor;
using ConstManifoldProcessorRcPtr = std::shared_ptr<const ManifoldProcessor>;

class ManifoldTransform {
  public:
    static ManifoldTransformRcPtr Create();
    ManifoldTransformRcPtr createEditableCopy() const;

    // The manifold (a loaded .cmf); its class name and method appear in the cache id.
    const Manifold& getManifold() const noexcept { return m_manifold; }
    void setManifold(const Manifold& manifold) { m_manifold = manifold; }
    // Where the manifold came from (for messages and the cache id; may be empty).
    const char* getSrc() const noexcept { return m_src.c_str(); }
    void setSrc(const char* src) { m_src = src ? src : ""; }

    ManifoldStyle getStyle() const noexcept { return m_style; }
    void setStyle(ManifoldStyle style) noexcept { m_style = style; }
    OCIO::TransformDirection getDirection() const noexcept { return m_direction; }
    void setDirection(OCIO::TransformDirection dir) noexcept { m_direction = dir; }

    double getStrength() const noexcept { return m_strength; }
    void setStrength(double s) noexcept { m_strength = s; }
    bool getKeepLightness() const noexcept { return m_keepLightness; }
    void setKeepLightness(bool keep) noexcept { m_keepLightness = keep; }
    // CIEDE2000 radius limiting PROJECT and SHIFT (0 = none).
    double getRadius() const noexcept { return m_radius; }
    void setRadius(double r) noexcept { m_radius = r; }
    // PROJECT: softness of the nearest colour, CIEDE2000 (0 = exact nearest; see LookParams).
    double getSoftness() const noexcept { return m_softness; }
    void setSoftness(double s) noexcept { m_softness = s; }
    // SHIFT's delta t (the second value only for a 2D manifold).
    void getShift(double (&dt)[2]) const noexcept { dt[0] = m_shift[0], dt[1] = m_shift[1]; }
    void setShift(const double (&dt)[2]) noexcept { m_shift[0] = dt[0], m_shift[1] = dt[1]; }

    // Throws OCIO::Exception naming the problem: no manifold, strength or radius out of range,
    // an inverse PROJECT (a projection has no inverse), a second shift on a curve.
    void validate() const;
    // Identifies everything that changes the output (manifold contents included).
    std::string getCacheID() const;
    // The core look this transform runs, direction resolved (validate() first).
    LookParams resolvedParams() const;

    // A processor that applies the transform; throws OCIO::Exception if validate() does. A
    // TABLE processor evaluates its table's nodes on demand, as its applications need them (the
    // same values as the baked table), in the threads of apply.
    ConstManifoldProcessorRcPtr getProcessor(
        ManifoldProcessorQuality quality = MANIFOLD_PROCESSOR_EXACT, int tableSize = 65) const;

  private:
    ManifoldTransform() = default;

    Manifold m_manifold;
    std::string m_src;
    ManifoldStyle m_style = MANIFOLD_STYLE_PROJECT;
    OCIO::TransformDirection m_direction = OCIO::TRANSFORM_DIR_FORWARD;
    double m_strength = 1.0;
    bool m_keepLightness = false;
    double m_radius = 0.0;
    double m_softness = 1.0;
    double m_shift[2] = {0, 0};
};

std::ostream& operator<<(std::ostream& os, const ManifoldTransform& t);

// Applies a ManifoldTransform to packed float RGB / RGBA buffers on the CPU, in parallel, like
// OCIO's CPUProcessor::apply. Scene-linear Rec.709 in and out for the colour styles.
class ManifoldProcessor {
  public:
    ManifoldProcessor(const ManifoldTransform& t, ManifoldProcessorQuality quality, int tableSize);

    // 32-bit float, 3 or 4 channels, packed (OCIO::PackedImageDesc with default strides);
    // throws OCIO::Exception otherwise. nthreads 0 = all cores.
    void apply(OCIO::ImageDesc& img, int nthreads = 0) const;
    void applyRGB(float* pixel) const;
    const char* getCacheID() const noexcept { return m_cacheId.c_str(); }
    const ManifoldLook& look() const noexcept { return m_look; }
    // TABLE quality: the table's nodes evaluated so far (0 for EXACT).
    size_t tableNodesEvaluated() const { return m_table ? m_table->nodesEvaluated() : 0; }
    // TABLE quality: the nodes evaluated so far, to keep for a later process (empty for EXACT),
    // and nodes kept earlier under this processor's cache id, checked before they are used
    // (PackedLookTable::adoptNodes; false if refused or EXACT).
    LookTableNodes tableNodes() const {
        return m_table ? m_table->evaluatedNodes() : LookTableNodes{};
    }
    bool adoptTableNodes(const LookTableNodes& nodes) const {
        return m_table && m_table->adoptNodes(nodes);
    }

  private:
    ManifoldLook m_look;
    std::unique_ptr<PackedLookTable> m_table;  // TABLE quality only
    std::string m_cacheId;
};

}  // namespace appear::ocio
