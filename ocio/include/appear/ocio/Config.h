#pragma once

// OpenColorIO configs that carry baked manifold looks: a new config of its own, or a copy of a
// studio config with the looks added (the original is never written).

#include <string>
#include <vector>

#include <OpenColorIO/OpenColorIO.h>

namespace appear::ocio {

namespace OCIO = OCIO_NAMESPACE;

// One baked look: its name in the config, its LUT file (relative to the config's folder) and
// whether it maps colours to colours (project, shift) or colours to coordinates (encode).
struct BakedLook {
    std::string name;         // "banana_project"
    std::string file;         // "banana_project.clf"
    std::string description;  // "banana SOM 1D: project strength 0.7"
    bool colourToColour = true;
    std::string inverseFile;  // encode looks: the decode LUT (empty: none)
};

// The colour space names a fresh config uses for scene-linear Rec.709 and sRGB.
inline constexpr const char* kLinearSpace = "Linear Rec.709";
inline constexpr const char* kSrgbSpace = "sRGB";

// A config with Linear Rec.709 (reference, scene_linear), sRGB, and for each colour look a look
// (process space linear), a colour space "<name>" (linear, look applied) and "<name> (sRGB)",
// and a view on the sRGB display; for each encode look a data colour space of coordinates.
OCIO::ConfigRcPtr CreateManifoldConfig(const std::vector<BakedLook>& looks);

// Adds the same looks and colour spaces to an editable copy of `base`; `linearSpace` names the
// base's scene-linear Rec.709 space (default: its scene_linear role). Throws OCIO::Exception if
// the base does not validate or the space is unknown.
OCIO::ConfigRcPtr AddManifoldLooks(const OCIO::ConstConfigRcPtr& base,
                                   const std::vector<BakedLook>& looks,
                                   const std::string& linearSpace = "");

}  // namespace appear::ocio
