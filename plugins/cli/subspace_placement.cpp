#include "subspace_placement.h"
#include "usage_error.h"
#include "validators.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <appear/image/mask.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::cli {

void addPlacementOptions(CLI::App* cmd, PlacementOptions& o) {
    cmd->add_option("--mask", o.mask,
                    "The instance in a larger photograph: a grey image of its size, white on the "
                    "instance (soft edges allowed)");
    cmd->add_option("--clone", o.clone,
                    "DX,DY: paste the edited instance as an additional one, displaced by (DX, DY) "
                    "pixels, instead of in place");
    cmd->add_option("--margin", o.margin,
                    "Room around a masked instance for shape edits, of its size")
        ->capture_default_str()
        ->check(inRange(0.0, 2.0));
    cmd->add_option("--correspond", o.correspond,
                    "QX,QY:RX,RY: align by hand instead of automatically: the image's point (QX, "
                    "QY), in its pixels, "
                    "is (RX, RY) on the reference canvas (reference.png of 'subspace inspect "
                    "--out-dir'); repeat, "
                    "2 or more for rotation");
}

PointMove parsePointPair(const std::string& text, const std::string& option,
                         const std::string& example) {
    PointMove m;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf:%lf,%lf%c", &m.fromX, &m.fromY, &m.toX, &m.toY, &tail) !=
            4 ||
        !std::isfinite(m.fromX) || !std::isfinite(m.fromY) || !std::isfinite(m.toX) ||
        !std::isfinite(m.toY))
        throw InputError(option + " '" + text + "': expected " + example);
    return m;
}

OIIO::ImageBuf readInstanceMask(const std::string& path) {
    if (path.empty()) return {};
    oiio::ReadOptions linear;
    linear.encoding = oiio::ColorEncoding::Linear;
    return oiio::toImageBuf(channelView(oiio::readImage(path, linear).image, 0), path);
}

oiio::InstancePlacement placementFor(const PlacementOptions& o, const OIIO::ImageBuf& mask,
                                     int width, int height) {
    oiio::InstancePlacement p;
    p.margin = o.margin;
    if (!o.clone.empty()) {
        char tail = 0;
        if (std::sscanf(o.clone.c_str(), "%d,%d%c", &p.dx, &p.dy, &tail) != 2)
            throw UsageError("--clone '" + o.clone + "': expected DX,DY in pixels, e.g. 180,0");
        p.mode = PasteMode::Clone;
    }
    for (const std::string& c : o.correspond)
        p.correspondences.push_back(
            parsePointPair(c, "--correspond", "QX,QY:RX,RY, e.g. 40,52:61,128"));
    if (mask.initialized()) {
        if (mask.spec().width != width || mask.spec().height != height)
            throw InputError(o.mask + ": the mask is " + std::to_string(mask.spec().width) + "x" +
                             std::to_string(mask.spec().height) + " but the image is " +
                             std::to_string(width) + "x" + std::to_string(height));
        p.mask = &mask;
    }
    return p;
}

std::string sidecar(const std::string& out, const std::string& what) {
    const std::filesystem::path p(out);
    return (p.parent_path() / (p.stem().string() + "-" + what + p.extension().string())).string();
}

std::vector<std::string> pathNames(const files::SubspaceFile& file, const std::vector<int>& path) {
    std::vector<std::string> names;
    for (int i : path)
        names.push_back(size_t(i) < file.record.images.size() ? file.record.images[size_t(i)]
                                                              : std::to_string(i));
    return names;
}

}  // namespace appear::cli
