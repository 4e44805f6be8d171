#include <appear/ocio/ManifoldTransform.h>

#include <string>

#include <appear/util/error.h>

namespace appear::ocio {

ManifoldProcessor::ManifoldProcessor(const ManifoldTransform& t, ManifoldProcessorQuality quality,
                                     int tableSize)
    : m_look(t.getManifold(), t.resolvedParams()), m_cacheId(t.getCacheID()) {
    if (quality == MANIFOLD_PROCESSOR_TABLE) {
        // Evaluated on demand: applying the table to one image costs what its colours need
        // (the same values as the whole table, which a bake writes).
        m_table = std::make_unique<PackedLookTable>(
            PackedLookTable::onDemand(m_look, HdrShaper{}, tableSize));
        m_cacheId += ":table" + std::to_string(tableSize);
    }
}

void ManifoldProcessor::apply(OCIO::ImageDesc& img, int nthreads) const {
    auto* packed = dynamic_cast<OCIO::PackedImageDesc*>(&img);
    if (!packed) throw OCIO::Exception("ManifoldProcessor: only packed images are supported");
    const long channels = packed->getNumChannels();
    if (packed->getBitDepth() != OCIO::BIT_DEPTH_F32)
        throw OCIO::Exception("ManifoldProcessor: only 32-bit float images are supported");
    if (channels != 3 && channels != 4)
        throw OCIO::Exception("ManifoldProcessor: images must be RGB or RGBA");
    const ptrdiff_t pixelBytes = ptrdiff_t(channels * sizeof(float));
    if (packed->getChanStrideBytes() != ptrdiff_t(sizeof(float)) ||
        packed->getXStrideBytes() != pixelBytes ||
        packed->getYStrideBytes() != pixelBytes * packed->getWidth() ||
        packed->getChannelOrder() !=
            (channels == 3 ? OCIO::CHANNEL_ORDERING_RGB : OCIO::CHANNEL_ORDERING_RGBA))
        throw OCIO::Exception(
            "ManifoldProcessor: only tightly packed RGB / RGBA images are supported");
    auto* data = static_cast<float*>(packed->getData());
    const size_t pixels = size_t(packed->getWidth()) * size_t(packed->getHeight());
    if (m_table)
        m_table->apply(data, pixels, int(channels), nthreads);
    else
        m_look.apply(data, pixels, int(channels), nthreads);
}

void ManifoldProcessor::applyRGB(float* pixel) const {
    if (m_table) {
        m_table->apply(pixel, 1, 3, 1);
        return;
    }
    const Rgb out = m_look.apply(Rgb{pixel[0], pixel[1], pixel[2]});
    pixel[0] = float(out.r), pixel[1] = float(out.g), pixel[2] = float(out.b);
}

}  // namespace appear::ocio
