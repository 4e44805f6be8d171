#include <appear/render/effect_plan.h>

#include <algorithm>
#include <cmath>

#include <appear/util/error.h>
#include <appear/util/text.h>

namespace appear {
namespace {

// A texture's brightest value in its first `channels` channels (1 for a scalar texture).
double brightest(const Texture& t, int channels) {
    double m = 0;
    const Image& im = t.image;
    const int c = std::min(channels, im.channels());
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x)
            for (int k = 0; k < c; ++k) m = std::max(m, double(im.at(x, y, k)));
    return m;
}

double maxChannel(const Rgb& c) {
    return std::max({c.r, c.g, c.b});
}

// The brightest albedo a material reaches anywhere (its textures multiply kd and ks).
double brightestAlbedo(const Scene& scene, const Material& m) {
    const auto scale = [&](int texture) {
        return texture == kNoTexture ? 1.0 : brightest(scene.textures[size_t(texture)], 3);
    };
    const double kd = maxChannel(m.kd) * scale(m.kdTexture);
    const double ks = maxChannel(m.ks) * scale(m.ksTexture);
    return kd + ks;
}

double sharpestExponent(const Scene& scene, const Material& m) {
    if (isBlack(m.ks)) return 0.0;
    const double scale =
        m.gTexture == kNoTexture ? 1.0 : brightest(scene.textures[size_t(m.gTexture)], 1);
    return std::min(kMaxPhongExponent, m.g * scale);
}

}  // namespace

void EffectPlanParams::validate() const {
    if (!(bounceThreshold > 0 && bounceThreshold < 1))
        throw InputError(
            concat("effect plan: the bounce threshold must be in (0, 1), not ", bounceThreshold));
    if (!(mirrorExponent > 0))
        throw InputError("effect plan: the mirror exponent must be positive");
    if (mapResolution < 2 || mapResolution > 4096)
        throw InputError(
            concat("effect plan: the map resolution must be in [2, 4096], not ", mapResolution));
}

EffectPlan planEffects(const Scene& scene, int requestedBounces, const EffectPlanParams& params) {
    params.validate();
    EffectPlan p;
    // Only the materials some triangle uses count.
    std::vector<bool> used(scene.materials.size(), false);
    for (int id : scene.mesh.materialIds) used[size_t(id)] = true;
    bool mirrors = false;
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        if (!used[i]) continue;
        const Material& m = scene.materials[i];
        p.brightestAlbedo = std::max(p.brightestAlbedo, brightestAlbedo(scene, m));
        const double g = sharpestExponent(scene, m);
        if (!isBlack(m.ks)) p.glossy = true;
        p.sharpestExponent = std::max(p.sharpestExponent, g);
        mirrors = mirrors || (!isBlack(m.ks) && g >= params.mirrorExponent);
        p.textures = p.textures || m.kdTexture != kNoTexture || m.ksTexture != kNoTexture ||
                     m.gTexture != kNoTexture;
        p.bumps = p.bumps || m.bumpTexture != kNoTexture;
        p.areaLights = p.areaLights || m.emits();
    }
    p.pointLights = !scene.pointLights.empty();
    p.environment = scene.environment.has_value();
    const bool lit = p.pointLights || p.areaLights || p.environment;
    p.caustics = mirrors && lit;
    const double w = params.mapResolution;
    p.mapExponentLimit = w * w / 8.0;
    p.sharperThanMaps = p.sharpestExponent > p.mapExponentLimit;
    p.requestedBounces = requestedBounces;
    // a^k ≥ threshold for k ≤ log(threshold) / log(a); an albedo of 1 or more never fades.
    const double a = p.brightestAlbedo;
    int keep = requestedBounces;
    if (a <= 0)
        keep = std::min(requestedBounces, 1);  // light reaches the first surface, goes no further
    else if (a < 1)
        keep = int(
            std::min<double>(requestedBounces,
                             // the tolerance keeps 3 for a = 0.1, t = 1e-3
                             std::floor(std::log(params.bounceThreshold) / std::log(a) + 1e-9)));
    p.bounces = std::max(std::min(requestedBounces, 1), keep);

    auto& d = p.decisions;
    d.push_back({"glossy reflection", p.glossy,
                 p.glossy ? concat("ks > 0; sharpest Phong exponent ", p.sharpestExponent)
                          : "every material has ks = 0: diffuse only"});
    d.push_back({"lobes sharper than the maps", p.sharperThanMaps,
                 concat("a ", params.mapResolution, "² map resolves g up to ", p.mapExponentLimit,
                        "; the scene's sharpest is ", p.sharpestExponent,
                        p.sharperThanMaps ? ": traced per pixel" : "")});
    d.push_back({"point-light shadow rays", p.pointLights,
                 concat(scene.pointLights.size(), " point light(s)")});
    d.push_back({"area lights", p.areaLights,
                 p.areaLights ? "emissive materials on triangles" : "no material emits"});
    d.push_back(
        {"environment", p.environment,
         p.environment ? "a latitude-longitude map lights escaping paths" : "no environment map"});
    d.push_back(
        {"caustics", p.caustics,
         p.caustics
             ? concat("near mirrors (g >= ", params.mirrorExponent, ") and light to reflect")
             : concat("no near mirror (g >= ", params.mirrorExponent, ") with light to reflect")});
    d.push_back(
        {"textures", p.textures, p.textures ? "kd, ks or g textures looked up" : "no textures"});
    d.push_back({"bump maps", p.bumps, p.bumps ? "height maps present" : "no bump maps"});
    d.push_back(
        {"bounces", p.bounces > 0,
         p.bounces < requestedBounces
             ? concat(p.bounces, " of ", requestedBounces, " requested: brightest albedo ",
                      significant(a, 3), ", so light reflected ", p.bounces + 1,
                      " times carries less than ", params.bounceThreshold, " of the emitted")
             : concat("all ", requestedBounces, " requested (brightest albedo ", significant(a, 3),
                      ")")});
    return p;
}

}  // namespace appear
