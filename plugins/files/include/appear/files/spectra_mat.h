#pragma once

#include <string>

#include <appear/color/spectral.h>

namespace appear::files {

// Reads a psychtoolbox-style MATLAB .mat file (PsychColorimetricMatFiles: sur_*, spd_*, T_*):
// the data matrix (wavelengths x spectra for sur_/spd_, curves x wavelengths for T_), its S_
// vector [start step count] and, when present, the labels_ struct array's 'label' strings.
// Throws InputError naming the file for anything else.
SpectralSet readSpectralMat(const std::string& path);

}  // namespace appear::files
