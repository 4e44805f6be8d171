#pragma once

// A collection's files sampled into a class histogram (`appear manifold histogram | build |
// family`): each file read by its kind (images by OpenImageIO, .csv colour lists, .mat measured
// reflectances rendered under a light) and handed to core's acquireCollection, which masks,
// exposes and samples it.

#include <functional>
#include <string>
#include <vector>

#include <appear/manifold/acquisition.h>
#include <appear/util/progress.h>

namespace appear::oiio {

// How measured reflectances (.mat inputs) become colours: which spectra, under what light,
// seen by whom.
struct SpectraLighting {
    std::string label;       // regular expression over the spectra's labels, any case; "" = all
    std::string illuminant;  // spd_*.mat[:column]; "" = spd_D65.mat beside the spectra
    // T_*.mat sensitivities: files named T_xyz* are CIE matching functions (colours as linear
    // Rec.709, adapted to D65), any other a camera (its RGB); "" = T_xyz1931.mat beside them.
    std::string observer;
};

// One input by its kind: a .csv colour list, a .mat set of reflectances rendered under the
// lighting, otherwise an image. Throws InputError naming the file.
AcquisitionInput readAcquisitionInput(const std::string& path, const SpectraLighting& lighting);

// Reads one file of a collection; throws InputError naming it. readAcquisitionInput above, or a
// reader that knows more kinds (plugins/openmesh's, which adds 3D models).
using AcquisitionFileReader = std::function<AcquisitionInput(const std::string& path)>;

// Samples `indices` of `files` (all of them, or one shard's), each read by `read`. With a
// `masksDir`, each image's mask is written there as NAME.mask.png (8-bit, white = kept); the
// folder must exist.
Acquisition acquireFiles(const std::vector<std::string>& files, const std::vector<size_t>& indices,
                         const AcquisitionParams& params, const AcquisitionFileReader& read,
                         const std::string& masksDir = "", int nthreads = 0,
                         const ProgressCallback& progress = {});

}  // namespace appear::oiio
