#include <appear/ocio/Bake.h>

#include <sstream>

#include <fmt/format.h>

#include <appear/balance/baselines.h>
#include <appear/util/error.h>

namespace appear::ocio {
namespace {

// A shaper table as OCIO's Lut1D (the same value in all three channels).
OCIO::Lut1DTransformRcPtr lut1d(const ShaperTable& t) {
    const auto& v = t.values();
    auto lut = OCIO::Lut1DTransform::Create(static_cast<unsigned long>(v.size()), false);
    for (size_t i = 0; i < v.size(); ++i)
        lut->setValue(static_cast<unsigned long>(i), v[i], v[i], v[i]);
    return lut;
}

}  // namespace

void BakeOptions::validate() const {
    if (size < 3 || size > 129)
        throw OCIO::Exception(
            fmt::format("bake: the 3D LUT size must be in [3, 129], got {}", size).c_str());
    if (shaperSize < 16 || shaperSize > 65536)
        throw OCIO::Exception(
            fmt::format("bake: the shaper size must be in [16, 65536], got {}", shaperSize)
                .c_str());
    if (interpolation != OCIO::INTERP_TETRAHEDRAL && interpolation != OCIO::INTERP_LINEAR)
        throw OCIO::Exception("bake: the interpolation must be tetrahedral or linear (trilinear)");
    try {
        shaper.validate();
    } catch (const InputError& e) {
        throw OCIO::Exception((std::string("bake: ") + e.what()).c_str());
    }
}

LookTable TabulateTransform(const ManifoldTransform& t, const BakeOptions& options) {
    options.validate();
    t.validate();
    const ManifoldLook look(t.getManifold(), t.resolvedParams());
    return tabulateLook(look, options.shaper, options.size, options.nthreads, options.progress);
}

OCIO::GroupTransformRcPtr TableToTransforms(const LookTable& table, const BakeOptions& options,
                                            const std::string& description) {
    auto group = OCIO::GroupTransform::Create();
    group->getFormatMetadata().addChildElement(OCIO::METADATA_DESCRIPTION, description.c_str());
    const HdrShaper& shaper = table.shaper;
    if (table.shaperIn) {
        // Range first: OCIO's Lut1D reads [0, 1]; the range scales 0..max onto it and clamps.
        auto range = OCIO::RangeTransform::Create();
        range->setMinInValue(0), range->setMaxInValue(shaper.maxLinear());
        range->setMinOutValue(0), range->setMaxOutValue(1);
        group->appendTransform(range);
        group->appendTransform(lut1d(ShaperTable(shaper, false, options.shaperSize)));
    } else {
        // Coordinates: an affine map of the table's domain onto [0, 1]^3.
        auto m = OCIO::MatrixTransform::Create();
        const Rgb lo = table.table.domainMin(), hi = table.table.domainMax();
        const double s[3] = {1 / (hi.r - lo.r), 1 / (hi.g - lo.g), 1 / (hi.b - lo.b)};
        const double mat[16] = {s[0], 0, 0, 0, 0, s[1], 0, 0, 0, 0, s[2], 0, 0, 0, 0, 1};
        const double off[4] = {-lo.r * s[0], -lo.g * s[1], -lo.b * s[2], 0};
        m->setMatrix(mat);
        m->setOffset(off);
        group->appendTransform(m);
    }
    const int size = table.table.size();
    auto lut = OCIO::Lut3DTransform::Create(static_cast<unsigned long>(size));
    lut->setInterpolation(options.interpolation);
    for (int b = 0; b < size; ++b)
        for (int g = 0; g < size; ++g)
            for (int r = 0; r < size; ++r) {
                const Rgb v = table.table.entry(r, g, b);
                lut->setValue(static_cast<unsigned long>(r), static_cast<unsigned long>(g),
                              static_cast<unsigned long>(b), float(v.r), float(v.g), float(v.b));
            }
    group->appendTransform(lut);
    if (table.shaperOut) {
        group->appendTransform(lut1d(ShaperTable(shaper, true, options.shaperSize)));
    }
    return group;
}

OCIO::GroupTransformRcPtr WhiteBalanceToTransforms(const Rgb& illuminant,
                                                   const std::string& description) {
    const Rgb g = correctionGains(illuminant);
    auto group = OCIO::GroupTransform::Create();
    group->getFormatMetadata().addChildElement(OCIO::METADATA_DESCRIPTION, description.c_str());
    auto m = OCIO::MatrixTransform::Create();
    const double mat[16] = {g.r, 0, 0, 0, 0, g.g, 0, 0, 0, 0, g.b, 0, 0, 0, 0, 1};
    m->setMatrix(mat);
    group->appendTransform(m);
    return group;
}

std::string WriteCLF(const OCIO::ConstGroupTransformRcPtr& group) {
    std::ostringstream os;
    group->write(OCIO::Config::CreateRaw(), "Academy/ASC Common LUT Format", os);
    return os.str();
}

std::string WriteResolveCube(const LookTable& table, const BakeOptions& options,
                             const std::string& title) {
    if (!table.shaperIn)
        throw OCIO::Exception(
            "bake: a .cube cannot hold a decode table (its input is not a colour); use CLF");
    const HdrShaper& shaper = table.shaper;
    // Resolve's flavour (1D shaper + 3D table in one file); OCIO's reader takes no TITLE there.
    std::string out =
        fmt::format("# {}\n# appear manifold look: 1D shaper over 0..{} then a {}^3 table\n", title,
                    shaper.maxLinear(), table.table.size());
    const int n = options.shaperSize;
    out += fmt::format(
        "LUT_1D_SIZE {}\nLUT_1D_INPUT_RANGE 0.0 {:.6f}\nLUT_3D_SIZE {}\nLUT_3D_INPUT_RANGE 0.0 "
        "1.0\n",
        n, shaper.maxLinear(), table.table.size());
    const ShaperTable forward(shaper, false, n);
    for (float e : forward.values()) out += fmt::format("{:.7f} {:.7f} {:.7f}\n", e, e, e);
    const int size = table.table.size();
    auto value = [&](double v) { return table.shaperOut ? shaper.decode(v) : v; };
    for (int b = 0; b < size; ++b)
        for (int g = 0; g < size; ++g)
            for (int r = 0; r < size; ++r) {
                const Rgb v = table.table.entry(r, g, b);
                out += fmt::format("{:.7g} {:.7g} {:.7g}\n", value(v.r), value(v.g), value(v.b));
            }
    return out;
}

}  // namespace appear::ocio
