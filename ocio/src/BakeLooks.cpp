#include <appear/ocio/BakeLooks.h>

#include <cctype>
#include <filesystem>
#include <sstream>

#include <fmt/core.h>

#include <appear/ocio/Config.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

namespace appear::ocio {

namespace {

namespace fs = std::filesystem;

std::string safeName(const std::string& s) {
    std::string out;
    for (char c : s)
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
    return out.empty() ? "manifold" : out;
}

// "<class>_<style>", the class name falling back to the manifold file's stem.
std::string lookName(const ManifoldTransform& t) {
    const std::string cls = t.getManifold().info().className;
    return safeName(cls.empty() ? fs::path(t.getSrc()).stem().string() : cls) + "_" +
           ManifoldStyleToString(t.getStyle());
}

// Core's input errors as OCIO exceptions naming `what`, the host's own style.
template <class F>
auto asOcio(const std::string& what, F&& f) {
    try {
        return f();
    } catch (const InputError& e) {
        throw OCIO::Exception((what + ": " + e.what()).c_str());
    }
}

// The base's relative search paths, made reachable from the output folder.
std::string searchPathsFrom(const OCIO::ConstConfigRcPtr& base, const std::string& basePath) {
    const fs::path baseDir = fs::absolute(basePath).parent_path();
    std::string paths = ".";
    for (int i = 0; i < base->getNumSearchPaths(); ++i) {
        const fs::path p = base->getSearchPath(i);
        paths += ":" + (p.is_absolute() ? p : baseDir / p).lexically_normal().string();
    }
    return paths;
}

}  // namespace

HdrShaper ShaperForStops(int stops) {
    HdrShaper s;
    s.stops = stops;
    s.sdrFraction = stops == 0 ? 1.0 : 0.85;
    return s;
}

BakedLookSet BakeLookSet(const std::vector<ConstManifoldTransformRcPtr>& transforms,
                         const LookSetOptions& options) {
    const BakeOptions& bo = options.bake;
    bo.validate();
    if (options.base) options.base->validate();
    BakedLookSet out;
    std::vector<BakedLook> looks;
    for (const ConstManifoldTransformRcPtr& given : transforms) {
        ManifoldTransformRcPtr t = given->createEditableCopy();
        t->validate();
        if (t->getStyle() == MANIFOLD_STYLE_DECODE) t->setStyle(MANIFOLD_STYLE_ENCODE);
        const std::string name = lookName(*t), src = t->getSrc();
        const bool encode = t->getStyle() == MANIFOLD_STYLE_ENCODE;
        Timer timer;
        const LookTable table = asOcio(src, [&] { return TabulateTransform(*t, bo); });
        const std::string desc =
            fmt::format("{} ({} {}D): {}", t->getManifold().info().className,
                        toString(t->getManifold().info().method), t->getManifold().dim(),
                        t->resolvedParams().toString());
        BakedLook look{name, name + ".clf", desc, !encode, ""};
        out.files.push_back({look.file, WriteCLF(TableToTransforms(table, bo, desc))});
        if (encode) {
            auto inverse = t->createEditableCopy();
            inverse->setStyle(MANIFOLD_STYLE_DECODE);
            const LookTable back = asOcio(src, [&] { return TabulateTransform(*inverse, bo); });
            look.inverseFile = lookName(*inverse) + ".clf";
            out.files.push_back({look.inverseFile, WriteCLF(TableToTransforms(back, bo, desc))});
        }
        if (options.cube && look.colourToColour)
            out.files.push_back({name + ".cube", WriteResolveCube(table, bo, desc)});
        out.looks.push_back({src, name, ManifoldStyleToString(t->getStyle()), timer.seconds()});
        looks.push_back(look);
    }
    OCIO::ConfigRcPtr cfg = options.base
                                ? AddManifoldLooks(options.base, looks, options.linearSpace)
                                : CreateManifoldConfig(looks);
    if (options.base) cfg->setSearchPath(searchPathsFrom(options.base, options.basePath).c_str());
    std::ostringstream os;
    cfg->serialize(os);
    out.files.push_back({"config.ocio", os.str()});
    return out;
}

}  // namespace appear::ocio
