#pragma once

// The acquisition options of `appear manifold histogram | build | family`, and the call that
// turns them into a histogram file (the pipeline is core's acquireCollection, fed by
// oiio::acquireFiles; this file only maps options).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <appear/files/histogram_file.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/acquisition.h>

#include "input_list.h"

namespace appear::cli {

struct AcquireOptions {
    std::vector<std::string> inputs;  // as given (files, folders, lists)
    std::string space = "lab";
    int bins = 16;
    int64_t samples = 4000000;  // k over the whole collection (thesis: millions)
    uint64_t seed = 1;
    std::string mask = "auto";     // auto: alpha if present, else background removal
    std::string bgStart = "auto";  // where the background cut starts: auto or frame
    std::string maskDir;           // write the masks used here (PNG), optional
    BackgroundParams background;
    std::string shard;              // "i/N" or empty
    std::string region = "all";     // all | top (the upper half: the sky of an environment map)
    std::string exposure = "auto";  // auto: float images exposed to their 99th percentile; none
    // Measured reflectances (.mat inputs): which spectra, under what light, seen by whom.
    std::string label;       // regular expression over the spectra's labels, any case; "" = all
    std::string illuminant;  // spd_*.mat[:column]; default spd_D65.mat beside the spectra
    std::string observer;    // T_*.mat: CIE matching functions or a camera; default T_xyz1931.mat
    int threads = 0;
};

struct AcquireResult {
    files::HistogramFile file;
    // What each input of file.inputs gave, in the same order; a bad one carries its error (said
    // on stderr and left out: a batch goes on, and the verb exits 1 at the end).
    std::vector<InputAcquired> acquired;
    size_t skipped() const;               // the bad inputs
    nlohmann::json perImageRows() const;  // the --json report's per_image rows
};

void addAcquireOptions(CLI::App* cmd, AcquireOptions& o);
// The inputs as files: expandInputs, except that a folder holding .obj models (with the mesh
// adapter) gives those, not the images beside them (their textures).
std::vector<std::string> acquisitionInputs(const std::vector<std::string>& args);
AcquireResult acquire(const AcquireOptions& o, bool showProgress);
// Why an acquisition holds no samples, naming the inputs that gave none and what to try (a tiny
// or flat image whose every pixel the background mask removed: --mask none); "" if it has some.
std::string whyNoSamples(const AcquireResult& r);
// The verb's exit code once its output is written: 0, or 1 (with a line saying how many) when
// bad inputs were skipped.
int skippedInputs(const char* verb, size_t skipped, size_t inputs);
// The output file's folder and --masks-out, made and proven writable before the images are read.
void prepareAcquireOutputs(const std::string& out, const AcquireOptions& o);

}  // namespace appear::cli
