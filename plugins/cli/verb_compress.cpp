// appear compress / decompress: chroma compression in a class manifold's coordinates (thesis
// §7.4.2). compress writes one .apc file per image (the codes, the manifold that decodes them,
// and 8-bit alpha when the image has one) and reports the bits and the round trip's CIEDE2000;
// decompress turns .apc files back into images.

#include <filesystem>

#include <fmt/core.h>

#include <appear/color/delta_e_image.h>
#include <appear/files/chroma_file.h>
#include <appear/files/cmf_format.h>
#include <appear/image/mask.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/compression.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

#include "batch.h"
#include "counted.h"
#include "input_list.h"
#include "usage_error.h"
#include "validators.h"
#include "verbs.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;

struct CompressOptions {
    BatchOptions batch;
    std::string manifold;
    std::vector<std::string> train;  // class photographs for trained codebooks (none: image ranges)
    int tBits = 8, t2Bits = 0, lightnessBits = 8, chromaStep = 2,
        zstdLevel = files::kDefaultZstdLevel;
    std::vector<int> residualBits = {5, 4};
};

ChromaBits bitsOf(const CompressOptions& o) {
    if (o.residualBits.size() > 2)
        throw UsageError("--residual-bits takes one or two widths (across[,along] or a[,b])");
    ChromaBits b;
    b.lightness = o.lightnessBits, b.t[0] = o.tBits, b.t[1] = o.t2Bits;
    b.residual[0] = o.residualBits.empty() ? 0 : o.residualBits[0];
    b.residual[1] = o.residualBits.size() > 1 ? o.residualBits[1] : 0;
    b.chromaStep = o.chromaStep;
    return b;
}

// The class coder's trained codebooks, fitted once on the --train photographs (their alpha, if
// any, masks the class's pixels).
ConditionalCodebooks trainCodebooks(const std::vector<std::string>& train,
                                    const ChromaCoordinates& coords, const ChromaBits& bits) {
    const std::vector<std::string> files = expandInputs(train);
    std::vector<Image> images;
    std::vector<std::vector<uint8_t>> masks;
    for (const std::string& f : files) {
        oiio::LoadedImage img = oiio::readImage(f);
        masks.push_back(img.hasAlpha ? alphaMask(img.image) : std::vector<uint8_t>{});
        images.push_back(std::move(img.image));
    }
    std::vector<ConstImageView> views(images.begin(), images.end());
    std::vector<std::span<const uint8_t>> spans(masks.begin(), masks.end());
    Timer t;
    ConditionalCodebooks cb = fitChromaCodebooks(views, spans, coords, bits);
    fmt::print(stderr, "compress: codebooks trained on {} in {:.1f} s\n",
               counted(files.size(), "photograph"), t.seconds());
    return cb;
}

int runCompress(const CompressOptions& o) {
    const Manifold m = files::readCmf(o.manifold);
    const ChromaBits bits = bitsOf(o);
    bits.validate(m.dim());
    const ChromaCoordinates coords(m);
    const int threads = o.batch.threadsPerJob();
    const ConditionalCodebooks codebooks =
        o.train.empty() ? ConditionalCodebooks{} : trainCodebooks(o.train, coords, bits);
    const nlohmann::json settings = {
        {"manifold", o.manifold},
        {"bits",
         {{"lightness", bits.lightness},
          {"t1", bits.t[0]},
          {"t2", bits.t[1]},
          {"residual", {bits.residual[0], bits.residual[1]}}}},
        {"chroma_step", bits.chromaStep},
        {"zstd_level", o.zstdLevel},
        {"quantisers",
         codebooks.empty() ? "uniform over each image's ranges" : "codebooks trained on the class"},
        {"chroma_bits_per_sample", bits.chromaBits()},
        {"nominal_bits_per_pixel", bits.nominalBitsPerPixel()}};
    return runBatch(
        "compress", o.batch, ".apc",
        [&](const std::string& in, const std::string& out) {
            const oiio::LoadedImage img = oiio::readImage(in);
            Timer timer;
            files::ChromaFile f;
            const std::vector<uint8_t> mask =
                img.hasAlpha ? alphaMask(img.image) : std::vector<uint8_t>{};
            f.codes = codebooks.empty()
                          ? encodeChroma(img.image, coords, bits, mask, threads)
                          : encodeChromaTrained(img.image, coords, bits, codebooks, threads);
            f.manifold = m;
            if (img.hasAlpha) f.alpha = channelBytes(img.image, 3);
            f.sourceType = img.storedType;
            const double seconds = timer.seconds();
            files::writeChromaFile(out, f, o.zstdLevel);
            // What the decoder will see, against the input (over the opaque pixels): the price of
            // these bits.
            const DeltaEStats s = summarizeDeltaE(
                deltaE2000Map(img.image, decodeChroma(f.codes, coords, threads), threads), mask);
            std::error_code ec;
            const double bytes = double(fs::file_size(out, ec));
            const double pixels = double(img.image.pixelCount());
            BatchResult r;
            r.row = {{"width", img.image.width()}, {"height", img.image.height()},
                     {"file_bytes", bytes},        {"file_bits_per_pixel", 8.0 * bytes / pixels},
                     {"mean_de00", s.mean},        {"p95_de00", s.p95},
                     {"max_de00", s.max},          {"encode_seconds", seconds}};
            r.summary = fmt::format("{:.2f} bits/pixel on disk, mean dE00 {:.2f}",
                                    8.0 * bytes / pixels, s.mean);
            return r;
        },
        settings);
}

struct DecompressOptions {
    BatchOptions batch;
    std::string ext = ".png", dataType;
};

int runDecompress(const DecompressOptions& o) {
    std::string ext = o.ext;
    if (ext.empty() || ext[0] != '.') ext = "." + ext;
    if (!oiio::canWriteFormat("x" + ext))
        throw UsageError("--ext " + o.ext + ": OpenImageIO has no writer for that format");
    const int threads = o.batch.threadsPerJob();
    return runBatch("decompress", o.batch, ext, [&](const std::string& in, const std::string& out) {
        const files::ChromaFile f = files::readChromaFile(in);
        const ChromaCoordinates coords(f.manifold);
        const Image rgb = decodeChroma(f.codes, coords, threads);
        const Image img = f.alpha.empty() ? rgb : withAlphaBytes(rgb, f.alpha);
        oiio::WriteOptions wo;
        wo.dataType = o.dataType;
        wo.keepType = f.sourceType;  // as the source was stored, unless --type says
        oiio::writeImage(out, img, wo);
        BatchResult r;
        r.row = {{"width", img.width()},
                 {"height", img.height()},
                 {"class", f.manifold.info().className}};
        return r;
    });
}

}  // namespace

void addCompressVerbs(CLI::App& app, ExitCode& exit) {
    auto* c = app.add_subcommand(
        "compress", "Compress images' chroma in a class manifold's coordinates (.apc files)");
    auto o = std::make_shared<CompressOptions>();
    addBatchOptions(c, o->batch);
    c->add_option("--class", o->manifold,
                  "The class manifold (.cmf) whose coordinates code the chroma")
        ->required();
    c->add_option("--t-bits", o->tBits, "Bits of the position along the manifold (t1), 1..16")
        ->capture_default_str();
    c->add_option("--t2-bits", o->t2Bits, "Bits of t2 (a 2D manifold only), 0..16")
        ->capture_default_str();
    c->add_option("--residual-bits", o->residualBits,
                  "Bits of the residual: across[,along] the curve (a[,b] for a patch), 0..16 each; "
                  "0 drops it")
        ->delimiter(',')
        ->capture_default_str();
    c->add_option("--lightness-bits", o->lightnessBits,
                  "Bits of CIELAB L over the image's range, 1..16; 0 keeps it exactly (32-bit "
                  "float)")
        ->capture_default_str();
    c->add_option("--chroma-step", o->chromaStep,
                  "Code the chroma once per NxN block of pixels, 1..4 (lightness stays per pixel "
                  "and guides the chroma's edges)")
        ->check(inRange(1, 4))
        ->capture_default_str();
    c->add_option("--zstd-level", o->zstdLevel,
                  "Effort of the entropy coder (zstd's level), 1..22: higher is smaller and slower")
        ->check(inRange(1, files::kMaxZstdLevel))
        ->capture_default_str();
    c->add_option("--train", o->train,
                  "Class photographs (files, folders, @lists; alpha masks the class) to train the "
                  "quantisers on: Lloyd-Max "
                  "codebooks spend the levels where the class's colours are, and are stored in "
                  "every .apc. Without it each "
                  "image's own ranges are quantised uniformly")
        ->expected(1, -1);
    c->footer(
        "Examples:\n  appear compress banana.png --class fruit.cmf -o banana.apc\n"
        "  appear compress shots/ --class fruit.cmf --t-bits 8 --residual-bits 0 --out-dir small/ "
        "--jobs 2 --json\n"
        "  appear compress new/ --class fruit.cmf --train fruit-photos/ --t-bits 4 --residual-bits "
        "1,1 --out-dir small/\n"
        "  appear decompress small/ --out-dir back/ --ext .exr\n"
        "The defaults are a codec (docs/apc.md): about half the bits of PNG at a mean CIEDE2000 "
        "under 0.5 on\nclass photographs; JPEG and WebP are smaller at that error "
        "(docs/benchmarks.md).\n"
        "Reports the bits per pixel on disk and the round trip's CIEDE2000 per image. Continues "
        "past a bad image\n"
        "and exits 1 if any failed. Inputs are never overwritten.");
    c->callback([o, &exit] { exit.value = runCompress(*o); });

    auto* d = app.add_subcommand("decompress", "Turn .apc files back into images");
    auto od = std::make_shared<DecompressOptions>();
    od->batch.inputExtensions = {".apc"};
    addBatchOptions(d, od->batch);
    d->add_option("--ext", od->ext, "Output format in --out-dir, by extension")
        ->capture_default_str();
    d->add_option(
         "--type", od->dataType,
         "Output storage: uint8, uint16, half, float (default: the input's where the format "
         "stores it, as oiiotool keeps it; docs/filters.md)")
        ->check(CLI::IsMember({"uint8", "uint16", "half", "float"}));
    d->footer(
        "Examples:\n  appear decompress banana.apc -o banana.png\n  appear decompress small/ "
        "--out-dir back/ --ext .exr --jobs 2");
    d->callback([od, &exit] { exit.value = runDecompress(*od); });
}

}  // namespace appear::cli
