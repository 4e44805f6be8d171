#include <appear/manifold/reduce.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/color/lab.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

#include "reduce_internal.h"

namespace appear {

const char* toString(SomInit i) {
    switch (i) {
        case SomInit::Random:
            return "random";
        case SomInit::Pca:
            return "pca";
        case SomInit::Mds:
            return "mds";
    }
    return "?";
}

SomInit parseSomInit(const std::string& text) {
    if (text == "random") return SomInit::Random;
    if (text == "pca") return SomInit::Pca;
    if (text == "mds") return SomInit::Mds;
    throw InputError("unknown SOM initialisation '" + text + "' (expected random, pca or mds)");
}

void ReductionParams::validate() const {
    auto fail = [](const std::string& m) { throw InputError("reduction: " + m); };
    if (dim != 1 && dim != 2) fail("dimension must be 1 or 2");
    if (pca.nodes1D < 2 || pca.nodes1D > 4096 || pca.nodes2D < 2 || pca.nodes2D > 256)
        fail("PCA nodes out of range");
    if (mds.nodes1D < 2 || mds.nodes1D > 4096 || mds.nodes2D < 2 || mds.nodes2D > 256)
        fail("MDS nodes out of range");
    if (!(mds.smoothness1D > 0 && mds.smoothness1D <= 1000) ||
        !(mds.smoothness2D > 0 && mds.smoothness2D <= 1000))
        fail("MDS smoothness s_m must be in (0, 1000]");
    if (mds.maxColours < 2 || mds.maxColours > 16384) fail("MDS maxColours must be in [2, 16384]");
    if (som.grid1D < 2 || som.grid1D > 4096 || som.grid2D < 2 || som.grid2D > 256)
        fail("SOM grid out of range");
    if (som.batch < 1 || som.batch > 65536) fail("SOM batch must be in [1, 65536]");
    if (som.steps1D < 1 || som.steps2D < 1 || som.steps1D > 10000000 || som.steps2D > 10000000)
        fail("SOM steps must be in [1, 1e7]");
    const int h = dim == 1 ? som.grid1D : som.grid2D;
    const double r0 = dim == 1 ? som.minRadius1D : som.minRadius2D;
    if (!(r0 >= 1 && r0 <= h / 2.0))
        fail("SOM minimum radius r0 must be in [1, h/2] = [1, " + std::to_string(h / 2.0) +
             "], got " + std::to_string(r0));
    if (som.bmuCandidates < 0) fail("SOM bmuCandidates must be >= 0");
}

std::vector<std::pair<std::string, std::string>> ReductionParams::describe() const {
    auto num = [](double v) {
        std::ostringstream os;
        os << v;
        return os.str();
    };
    std::vector<std::pair<std::string, std::string>> p;
    switch (method) {
        case ReductionMethod::Pca:
            p.push_back({"nodes", num(dim == 1 ? pca.nodes1D : pca.nodes2D)});
            break;
        case ReductionMethod::Mds:
            p.push_back({"s_m", num(dim == 1 ? mds.smoothness1D : mds.smoothness2D)});
            p.push_back({"nodes", num(dim == 1 ? mds.nodes1D : mds.nodes2D)});
            break;
        case ReductionMethod::Som:
            p.push_back({"h", num(dim == 1 ? som.grid1D : som.grid2D)});
            p.push_back({"s", num(som.batch)});
            p.push_back({"t", num(dim == 1 ? som.steps1D : som.steps2D)});
            p.push_back({"r0", num(dim == 1 ? som.minRadius1D : som.minRadius2D)});
            p.push_back({"init", appear::toString(som.init)});
            p.push_back({"bmu_candidates", num(som.bmuCandidates)});
            p.push_back({"seed", num(double(som.seed))});
            break;
    }
    return p;
}

std::string ReductionParams::toString() const {
    std::ostringstream os;
    os << appear::toString(method) << " " << dim << "D(";
    bool first = true;
    for (const auto& [k, v] : describe()) {
        os << (first ? "" : ", ") << k << "=" << v;
        first = false;
    }
    os << ")";
    return os.str();
}

Manifold reduce(const CompactColors& colours, const ReductionParams& params, int nthreads,
                const ProgressCallback& progress) {
    params.validate();
    if (colours.points.empty()) throw InputError("reduction: no colours to reduce");
    // compactColors fills the three in step.
    APPEAR_CHECK_EQ(colours.points.size(), colours.density.size());
    APPEAR_CHECK_EQ(colours.points.size(), colours.cells.size());
    switch (params.method) {
        case ReductionMethod::Pca:
            return detail::reducePca(colours, params);
        case ReductionMethod::Mds:
            return detail::reduceMds(colours, params, nthreads, progress);
        case ReductionMethod::Som:
            return detail::reduceSom(colours, params, nthreads, progress);
    }
    APPEAR_CHECK(!"a ReductionMethod without a case");
    return {};
}

namespace detail {

Lab sourceToLab(SourceSpace space, const Rgb& c) {
    if (space == SourceSpace::Lab) return {c.r, c.g, c.b};
    return linearRgbToLab(fromSourceSpace(space, c));
}

Rgb labToSource(SourceSpace space, const Lab& lab) {
    if (space == SourceSpace::Lab) return {lab.L, lab.a, lab.b};
    return toSourceSpace(space, labToLinearRgb(lab));
}

std::vector<Lab> coloursAsLab(const CompactColors& colours) {
    std::vector<Lab> out;
    out.reserve(colours.points.size());
    for (const Rgb& p : colours.points) out.push_back(sourceToLab(colours.space, p));
    return out;
}

namespace {

double chroma(SourceSpace space, const Rgb& c) {
    const Lab l = sourceToLab(space, c);
    return std::hypot(l.a, l.b);
}

}  // namespace

void orientGrid(SourceSpace space, int width, int height, std::vector<Rgb>& nodes) {
    auto at = [&](int i, int j) -> Rgb& { return nodes[size_t(j) * size_t(width) + size_t(i)]; };
    // Compare the mean luminance of the first and last column (row for t2).
    double first = 0, last = 0;
    for (int j = 0; j < height; ++j) {
        first += sourceLuminance(space, at(0, j));
        last += sourceLuminance(space, at(width - 1, j));
    }
    if (last < first)
        for (int j = 0; j < height; ++j) std::reverse(&at(0, j), &at(0, j) + width);
    if (height < 2) return;
    double bottom = 0, top = 0;
    for (int i = 0; i < width; ++i) {
        bottom += chroma(space, at(i, 0));
        top += chroma(space, at(i, height - 1));
    }
    if (top < bottom)
        for (int j = 0; j < height / 2; ++j)
            for (int i = 0; i < width; ++i) std::swap(at(i, j), at(i, height - 1 - j));
}

Manifold finishManifold(const CompactColors& colours, const ReductionParams& params, int width,
                        int height, std::vector<Rgb> nodes, std::vector<std::string> notes) {
    orientGrid(colours.space, width, height, nodes);
    std::vector<Lab> nodeLab;
    nodeLab.reserve(nodes.size());
    for (const Rgb& n : nodes) nodeLab.push_back(sourceToLab(colours.space, n));
    const std::vector<Lab> lab = coloursAsLab(colours);
    std::vector<double> density(nodes.size(), 0.0);
    for (size_t c = 0; c < lab.size(); ++c) {
        size_t best = 0;
        double bestD = INFINITY;
        for (size_t k = 0; k < nodeLab.size(); ++k) {
            const double dL = nodeLab[k].L - lab[c].L, da = nodeLab[k].a - lab[c].a,
                         db = nodeLab[k].b - lab[c].b;
            const double d = dL * dL + da * da + db * db;
            if (d < bestD) bestD = d, best = k;
        }
        density[best] += colours.density[c];
    }
    ManifoldInfo info;
    info.method = params.method;
    info.parameters = params.describe();
    info.provenance = std::move(notes);
    return Manifold(colours.space, params.dim, width, height, std::move(nodes), std::move(density),
                    std::move(info));
}

}  // namespace detail
}  // namespace appear
