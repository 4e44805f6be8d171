#include <appear/oiio/acquisition.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <appear/color/lab.h>
#include <appear/color/spectral.h>
#include <appear/color/srgb.h>
#include <appear/files/colour_csv.h>
#include <appear/files/file_name.h>
#include <appear/files/spectra_mat.h>
#include <appear/image/mask.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::oiio {

namespace fs = std::filesystem;

namespace {

AcquisitionInput colourList(const std::string& path) {
    const files::ColourList list = files::readColourCsv(path);
    AcquisitionInput in;
    in.kind = "colour list";
    for (const Rgb& c : list.values)
        in.colours.push_back(list.space == files::ColourList::Space::Lab
                                 ? labToLinearRgb({c.r, c.g, c.b})
                                 : srgbDecode(c));
    in.weights = list.weights;
    return in;
}

AcquisitionInput spectra(const std::string& path, const SpectraLighting& lighting) {
    const fs::path folder = fs::path(path).parent_path();
    std::string light =
        lighting.illuminant.empty() ? (folder / "spd_D65.mat").string() : lighting.illuminant;
    size_t column = 0;
    if (const size_t colon = light.rfind(':'); colon != std::string::npos && colon > 1) {
        const std::string digits = light.substr(colon + 1);
        if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit))
            throw InputError(light + ": the column after ':' must be a number");
        column = size_t(std::stoul(digits));
        light = light.substr(0, colon);
    }
    const std::string observer =
        lighting.observer.empty() ? (folder / "T_xyz1931.mat").string() : lighting.observer;
    const bool cie = fs::path(observer).filename().string().rfind("T_xyz", 0) == 0;
    const SpectralSet all = files::readSpectralMat(path);
    SpectralSet set;
    try {
        set = spectraMatching(all, lighting.label);
    } catch (const InputError& e) {
        throw InputError(path + ": " + e.what());
    }
    if (set.spectra.empty())
        throw InputError(path + ": no spectrum's label matches '" + lighting.label + "'");
    AcquisitionInput in;
    in.kind = "spectra";
    const SpectralSet illuminant = files::readSpectralMat(light);
    const SpectralSet sensitivities = files::readSpectralMat(observer);
    try {
        in.colours = renderReflectances(set, illuminant, column, sensitivities, cie);
    } catch (const InputError& e) {
        throw InputError(path + " under " + light + ": " + e.what());
    }
    in.weights.assign(in.colours.size(), 1.0);
    return in;
}

}  // namespace

AcquisitionInput readAcquisitionInput(const std::string& path, const SpectraLighting& lighting) {
    AcquisitionInput in;
    if (files::lowerExtension(path) == ".csv") {
        in = colourList(path);
    } else if (files::lowerExtension(path) == ".mat") {
        in = spectra(path, lighting);
    } else {
        LoadedImage img = readImage(path);
        in.floatStorage =
            img.storedType == "half" || img.storedType == "float" || img.storedType == "double";
        in.hasAlpha = img.hasAlpha;
        in.image = std::move(img.image);
    }
    in.name = path;
    return in;
}

Acquisition acquireFiles(const std::vector<std::string>& files, const std::vector<size_t>& indices,
                         const AcquisitionParams& params, const AcquisitionFileReader& readFile,
                         const std::string& masksDir, int nthreads,
                         const ProgressCallback& progress) {
    if (!masksDir.empty() && !fs::is_directory(masksDir))
        throw InputError(masksDir + ": the masks folder does not exist");
    const auto read = [&](size_t i) { return readFile(files[i]); };
    MaskObserver save;
    if (!masksDir.empty())
        save = [&](size_t i, const std::vector<uint8_t>& mask, int w, int h) {
            const std::string name = fs::path(files[i]).stem().string() + ".mask.png";
            writeImage((fs::path(masksDir) / name).string(), maskImage(mask, w, h),
                       {ColorEncoding::Linear, "uint8", ""});
        };
    return acquireCollection(files.size(), indices, read, params, nthreads, progress, save);
}

}  // namespace appear::oiio
