#pragma once

// Bakes a ManifoldTransform into transforms stock OpenColorIO reads: a ProcessList of
// [Range 0..max -> 0..1, Lut1D shaper, Lut3D, Lut1D inverse shaper] written as CLF by OCIO's own
// writer, and a Resolve-style .cube (1D shaper + 3D table) for tools without CLF.

#include <iosfwd>
#include <string>

#include <OpenColorIO/OpenColorIO.h>

#include <appear/color/shaper.h>
#include <appear/manifold/look_table.h>
#include <appear/ocio/ManifoldTransform.h>
#include <appear/util/progress.h>

namespace appear::ocio {

struct BakeOptions {
    int size = 65;  // 3D table nodes per axis, 3..129
    OCIO::Interpolation interpolation = OCIO::INTERP_TETRAHEDRAL;
    HdrShaper shaper;       // scene-linear range of the table
    int shaperSize = 4096;  // 1D shaper entries
    int nthreads = 0;
    ProgressCallback progress;  // the tabulation's progress, per look ("look table")
    void validate() const;      // throws OCIO::Exception
};

// The tabulated look (the science, from core) for the transform.
LookTable TabulateTransform(const ManifoldTransform& t, const BakeOptions& options);

// The OCIO transforms that apply `table` (Range, Lut1D, Lut3D, Lut1D as the table needs).
OCIO::GroupTransformRcPtr TableToTransforms(const LookTable& table, const BakeOptions& options,
                                            const std::string& description);

// A white-balance correction (von Kries: RGB divided by the illuminant normalised to unit
// luminance) as a CLF Matrix op, for pipelines that apply the estimate without appear.
OCIO::GroupTransformRcPtr WhiteBalanceToTransforms(const Rgb& illuminant,
                                                   const std::string& description);

// CLF text through OCIO's GroupTransform::write.
std::string WriteCLF(const OCIO::ConstGroupTransformRcPtr& group);
// Resolve .cube text (LUT_1D_SIZE / LUT_1D_INPUT_RANGE shaper, then LUT_3D_SIZE). A .cube has
// no inverse shaper, so the 3D entries hold the decoded (scene-linear) values.
std::string WriteResolveCube(const LookTable& table, const BakeOptions& options,
                             const std::string& title);

}  // namespace appear::ocio
