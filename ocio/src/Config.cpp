#include <appear/ocio/Config.h>

namespace appear::ocio {
namespace {

OCIO::FileTransformRcPtr lutFile(const std::string& file) {
    auto f = OCIO::FileTransform::Create();
    f->setSrc(file.c_str());
    f->setInterpolation(OCIO::INTERP_BEST);
    return f;
}

// sRGB encoded -> linear, as OCIO's ExponentWithLinearTransform defines it (forward = decode).
OCIO::TransformRcPtr srgbToLinear() {
    auto t = OCIO::ExponentWithLinearTransform::Create();
    t->setGamma({2.4, 2.4, 2.4, 1.0});
    t->setOffset({0.055, 0.055, 0.055, 0.0});
    return t;
}

void addLooks(OCIO::Config& cfg, const std::vector<BakedLook>& looks, const std::string& linear,
              const std::string& display) {
    for (const BakedLook& l : looks) {
        if (!l.colourToColour) {
            // Coordinates are data: from the reference through the encode LUT, back through decode.
            auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
            cs->setName(l.name.c_str());
            cs->setFamily("appear/manifold coordinates");
            cs->setDescription(l.description.c_str());
            cs->setEncoding("data");
            auto to = OCIO::GroupTransform::Create();
            to->appendTransform(OCIO::ColorSpaceTransform::Create());
            auto from = OCIO::GroupTransform::Create();
            auto toLinear = OCIO::ColorSpaceTransform::Create();
            toLinear->setSrc(OCIO::ROLE_REFERENCE), toLinear->setDst(linear.c_str());
            from->appendTransform(toLinear);
            from->appendTransform(lutFile(l.file));
            cs->setTransform(from, OCIO::COLORSPACE_DIR_FROM_REFERENCE);
            if (!l.inverseFile.empty()) {
                auto back = OCIO::GroupTransform::Create();
                back->appendTransform(lutFile(l.inverseFile));
                auto toRef = OCIO::ColorSpaceTransform::Create();
                toRef->setSrc(linear.c_str()), toRef->setDst(OCIO::ROLE_REFERENCE);
                back->appendTransform(toRef);
                cs->setTransform(back, OCIO::COLORSPACE_DIR_TO_REFERENCE);
            }
            cfg.addColorSpace(cs);
            continue;
        }
        auto look = OCIO::Look::Create();
        look->setName(l.name.c_str());
        look->setProcessSpace(linear.c_str());
        look->setDescription(l.description.c_str());
        look->setTransform(lutFile(l.file));
        cfg.addLook(look);
        // The look as colour spaces too, for tools that only convert (oiiotool --colorconvert).
        for (bool srgb : {false, true}) {
            auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
            const std::string name = l.name + (srgb ? " (sRGB)" : "");
            cs->setName(name.c_str());
            cs->setFamily("appear/manifold looks");
            cs->setDescription(l.description.c_str());
            cs->setEncoding(srgb ? "sdr-video" : "scene-linear");
            auto from = OCIO::GroupTransform::Create();
            auto toLinear = OCIO::ColorSpaceTransform::Create();
            toLinear->setSrc(OCIO::ROLE_REFERENCE), toLinear->setDst(linear.c_str());
            from->appendTransform(toLinear);
            from->appendTransform(lutFile(l.file));
            if (srgb) {
                auto encode = srgbToLinear();
                encode->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
                from->appendTransform(encode);
            }
            cs->setTransform(from, OCIO::COLORSPACE_DIR_FROM_REFERENCE);
            cfg.addColorSpace(cs);
        }
        if (!display.empty())
            cfg.addDisplayView(display.c_str(), l.name.c_str(), kSrgbSpace, l.name.c_str());
    }
}

}  // namespace

OCIO::ConfigRcPtr CreateManifoldConfig(const std::vector<BakedLook>& looks) {
    auto cfg = OCIO::Config::CreateRaw()->createEditableCopy();
    cfg->setMajorVersion(2);
    cfg->setMinorVersion(1);
    cfg->setName("appear manifold looks");
    cfg->setDescription(
        "Colour-manifold looks baked by appear (CLF: 1D shaper, 3D LUT, inverse shaper)");
    cfg->setSearchPath(".");
    // CreateRaw's own "raw" space stays (as data); the reference is scene-linear Rec.709.
    auto linear = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    linear->setName(kLinearSpace);
    linear->setFamily("appear");
    linear->setEncoding("scene-linear");
    linear->setDescription("Scene-linear Rec.709 primaries, D65 white (the reference)");
    cfg->addColorSpace(linear);
    auto srgb = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    srgb->setName(kSrgbSpace);
    srgb->setFamily("appear");
    srgb->setEncoding("sdr-video");
    srgb->setDescription("sRGB (IEC 61966-2-1) encoded Rec.709");
    srgb->setTransform(srgbToLinear(), OCIO::COLORSPACE_DIR_TO_REFERENCE);
    cfg->addColorSpace(srgb);
    cfg->setRole(OCIO::ROLE_REFERENCE, kLinearSpace);
    cfg->setRole(OCIO::ROLE_SCENE_LINEAR, kLinearSpace);
    cfg->setRole(OCIO::ROLE_DEFAULT, kSrgbSpace);
    cfg->setRole(OCIO::ROLE_COLOR_PICKING, kSrgbSpace);
    cfg->setRole(OCIO::ROLE_DATA, "raw");
    cfg->setRole(OCIO::ROLE_INTERCHANGE_SCENE, kLinearSpace);
    cfg->addDisplayView("sRGB", "Standard", kSrgbSpace, "");
    cfg->setActiveDisplays("sRGB");
    addLooks(*cfg, looks, kLinearSpace, "sRGB");
    std::string views = "Standard";
    for (const BakedLook& l : looks)
        if (l.colourToColour) views += ", " + l.name;
    cfg->setActiveViews(views.c_str());
    cfg->validate();
    return cfg;
}

OCIO::ConfigRcPtr AddManifoldLooks(const OCIO::ConstConfigRcPtr& base,
                                   const std::vector<BakedLook>& looks,
                                   const std::string& linearSpace) {
    base->validate();
    auto cfg = base->createEditableCopy();
    std::string linear = linearSpace;
    if (linear.empty()) {
        if (!cfg->hasRole(OCIO::ROLE_SCENE_LINEAR))
            throw OCIO::Exception(
                "the base config has no scene_linear role: name its linear Rec.709 space");
        linear = cfg->getColorSpace(OCIO::ROLE_SCENE_LINEAR)->getName();  // roles resolve by name
    }
    if (!cfg->getColorSpace(linear.c_str()))
        throw OCIO::Exception(("the base config has no colour space '" + linear + "'").c_str());
    // The LUTs sit next to the new config: make sure its search path finds them first.
    const std::string path = cfg->getSearchPath();
    cfg->setSearchPath(path.empty() ? "." : (".:" + path).c_str());
    addLooks(*cfg, looks, linear, "");
    cfg->validate();
    return cfg;
}

}  // namespace appear::ocio
