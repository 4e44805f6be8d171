#pragma once

// A set of manifold looks baked for stock OpenColorIO, as `appear ocio bake` and `appear ocio
// config` write it: per look a CLF (and a Resolve .cube for colour looks), an encode look's
// decode CLF, and a config.ocio that names them all. Everything is returned in memory, so the
// caller writes all of it or nothing.

#include <string>
#include <vector>

#include <OpenColorIO/OpenColorIO.h>

#include <appear/ocio/Bake.h>
#include <appear/ocio/ManifoldTransform.h>

namespace appear::ocio {

struct LookSetOptions {
    BakeOptions bake;
    bool cube = true;  // also a Resolve .cube for each colour-to-colour look
    // Add the looks to a copy of this config instead of a new one (null: a new config). Its
    // relative search paths are kept reachable from the output folder through basePath's folder.
    OCIO::ConstConfigRcPtr base;
    std::string basePath;
    std::string linearSpace;  // the base's scene-linear Rec.709 space ("": its scene_linear role)
};

// HDR headroom of the baked tables: `stops` above 1.0, with 85% of the shaper's range for the
// display range [0, 1] (all of it when stops = 0).
HdrShaper ShaperForStops(int stops);

struct BakedFile {
    std::string name;   // relative to the output folder: "fruit_project.clf", "config.ocio"
    std::string bytes;  // the file's contents
};

struct BakedLookReport {
    std::string src, name, style;
    double seconds = 0;
};

struct BakedLookSet {
    std::vector<BakedFile> files;  // the LUTs in look order, config.ocio last
    std::vector<BakedLookReport> looks;
};

// Bakes `transforms` (each with its src set to the manifold's file, which names the look when
// the manifold has no class name). A DECODE look is baked as the inverse of the ENCODE look,
// so one coordinates space goes both ways. Throws OCIO::Exception naming the look or the base.
BakedLookSet BakeLookSet(const std::vector<ConstManifoldTransformRcPtr>& transforms,
                         const LookSetOptions& options);

}  // namespace appear::ocio
