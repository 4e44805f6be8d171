// Compression in manifold coordinates (issue 5, thesis §7.4.2): rate-distortion curves on real
// class photographs (the samples' RGBA cut-outs, opaque pixels), against uniform CIELAB and
// uniform sRGB at equal bits.
//
// Train / test: per class, even-numbered photographs train the manifold (and the fixed ranges of
// the class coders), odd-numbered ones are coded. Two ways to set the quantisers' ranges, for the
// manifold and for CIELAB alike: each image's own (side information, not counted) or the
// class's, fitted on the training photographs (no side information). A third CIELAB baseline
// uses the ICC 8-bit encoding's fixed [-128, 127]. And the class coders with trained quantisers
// (Lloyd–Max codebooks fitted on the training photographs, no side information): the manifold's
// (t, then the residual given t) and, as the ablation that separates the coordinates' share of
// the gain from the quantisers', CIELAB's (a, then b given a).
//
// For every chroma budget B (bits per pixel beyond lightness) every split of B over the coder's
// coordinates is run; the split with the lowest mean CIEDE2000 over the test photographs is the
// curve's point (the same rule for every method). Lightness is kept for the equal-chroma curves;
// for the comparison with sRGB, which has no separate lightness, lightness is quantised to 8
// bits and the x axis is all bits per pixel.
//
// Writes compression_rd.csv (every run), compression_rd_best.csv (the curves: the best split per
// budget) and compression_rd.png (gnuplot, two panels).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <span>
#include <sstream>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e_image.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/compression.h>
#include <appear/manifold/reduce.h>
#include <appear/util/timer.h>

#include "bench_images.h"
#include "sweep.h"

using namespace appear;

namespace {

struct Photo {
    std::string klass;
    Image rgb;  // linear RGB, 3 channels
    std::vector<uint8_t> mask;
    Histogram3 histogram{SourceSpace::Lab, 16};
};

struct Scores {
    double meanDeltaE = 0, psnr = 0;
};

// Mean CIEDE2000 and PSNR (sRGB-encoded, peak 1) over the photograph's opaque pixels.
Scores score(const Photo& p, const Image& decoded) {
    const Image map = deltaE2000Map(p.rgb, decoded, 2);
    Image a(p.rgb.width(), p.rgb.height(), 3), b(a.width(), a.height(), 3);
    srgbEncodeImage(p.rgb, a.view(), 2), srgbEncodeImage(decoded, b.view(), 2);
    double de = 0, se = 0;
    int64_t n = 0;
    for (int64_t i = 0; i < map.pixelCount(); ++i) {
        if (!p.mask[size_t(i)]) continue;
        de += map.data()[i];
        for (int k = 0; k < 3; ++k) {
            const double d = std::clamp(double(a.data()[3 * i + k]), 0.0, 1.0) -
                             std::clamp(double(b.data()[3 * i + k]), 0.0, 1.0);
            se += d * d;
        }
        ++n;
    }
    n = std::max<int64_t>(n, 1);
    const double mse = se / double(3 * n);
    return {de / double(n), mse > 1e-20 ? 10.0 * std::log10(1.0 / mse) : 200.0};
}

struct Run {
    std::string method, allocation;
    int chromaBits = 0, totalBits = 0;
    double meanDeltaE = 0, psnr = 0, mpixPerSecond = 0;
};

}  // namespace

int main(int argc, char** argv) {
    const bench::SweepOptions opt = bench::parseSweepOptions(
        argc, argv, "compression in manifold coordinates: rate-distortion on class photographs");
    const std::vector<std::string> classes =
        opt.smoke   ? std::vector<std::string>{"fruit"}
        : opt.quick ? std::vector<std::string>{"fruit", "flowers"}
                    : std::vector<std::string>{"fruit", "vegetables", "flowers", "birds"};
    const std::map<std::string, std::string> folders = {{"fruit", "stamps/food/fruit"},
                                                        {"vegetables", "stamps/food/vegetables"},
                                                        {"flowers", "stamps/plants/flowers"},
                                                        {"birds", "stamps/animals/birds"}};
    std::vector<Photo> photos;
    for (const std::string& c : classes) {
        std::string source;
        std::vector<Image> images = bench::benchSampleImages(folders.at(c),
                                                             opt.smoke   ? 4
                                                             : opt.quick ? 8
                                                                         : 64,
                                                             &source);
        for (Image& img : images) {
            Photo p;
            p.klass = c;
            p.mask = alphaMask(img);
            p.rgb = Image(img.width(), img.height(), 3);
            for (int64_t i = 0; i < img.pixelCount(); ++i)
                for (int k = 0; k < 3; ++k) p.rgb.data()[3 * i + k] = img.data()[4 * i + k];
            addImageSamples(p.histogram, img, p.mask, 200000, 1, photos.size());
            photos.push_back(std::move(p));
        }
    }
    if (photos.size() < 2) {
        std::printf(
            "compression sweep: the class photographs are not fetched (scripts/fetch-samples); "
            "nothing to do\n");
        return 0;
    }
    // Train / test split per class: even-numbered photographs train (the manifold, and the class
    // ranges of the fixed-range coders), odd-numbered ones are coded.
    std::map<std::string, std::vector<size_t>> train, test;
    std::map<std::string, int> seen;
    for (size_t i = 0; i < photos.size(); ++i)
        (seen[photos[i].klass]++ % 2 == 0 ? train : test)[photos[i].klass].push_back(i);
    std::map<std::string, std::unique_ptr<ChromaCoordinates>> coders;
    std::map<std::string, std::vector<ConstImageView>> trainImages;
    std::map<std::string, std::vector<std::span<const uint8_t>>> trainMasks;
    size_t tested = 0;
    for (const std::string& c : classes) {
        Histogram3 h(SourceSpace::Lab, 16);
        for (size_t i : train[c])
            h.merge(photos[i].histogram), trainImages[c].push_back(photos[i].rgb),
                trainMasks[c].push_back(photos[i].mask);
        ReductionParams rp;
        rp.method = ReductionMethod::Som;
        coders[c] =
            std::make_unique<ChromaCoordinates>(reduce(compactColors(h, DensityParams{}), rp, 2));
        tested += test[c].size();
    }
    std::printf(
        "compression sweep: %zu photographs in %zu classes, %zu coded with SOM 1D coders of the "
        "others\n",
        photos.size(), classes.size(), tested);
    std::map<std::string, LabRanges> labRanges;
    for (const std::string& c : classes)
        labRanges[c] = fitLabRanges(trainImages[c], trainMasks[c], 2);
    std::vector<Run> runs;
    // Mean over the test photographs of every class; code(class, photo index) returns the decoded
    // image.
    auto average = [&](const std::string& method, const std::string& allocation, int chroma,
                       int total, const std::function<Image(const std::string&, size_t)>& code) {
        Run r{method, allocation, chroma, total};
        double seconds = 0, pixels = 0;
        for (const std::string& c : classes)
            for (size_t i : test[c]) {
                Timer t;
                const Image out = code(c, i);
                seconds += t.seconds(), pixels += double(photos[i].rgb.pixelCount());
                const Scores s = score(photos[i], out);
                r.meanDeltaE += s.meanDeltaE / double(tested), r.psnr += s.psnr / double(tested);
            }
        r.mpixPerSecond = pixels / 1e6 / std::max(seconds, 1e-9);
        runs.push_back(r);
        return r;
    };
    std::map<std::pair<std::string, int>, Run> best;  // (method, chroma bits) -> best split
    auto keep = [&](const Run& r) {
        auto key = std::make_pair(r.method, r.chromaBits);
        if (!best.count(key) || r.meanDeltaE < best[key].meanDeltaE) best[key] = r;
    };
    const std::vector<int> budgets = opt.smoke   ? std::vector<int>{3, 6}
                                     : opt.quick ? std::vector<int>{2, 4, 6, 8, 10}
                                                 : std::vector<int>{2, 4, 6, 8, 10, 12};
    for (int lightness : {0, 8}) {
        const std::string suffix = lightness ? "-L8" : "";
        for (int B : budgets) {
            for (int t = 1; t <= B; ++t)
                for (int r1 = 0; r1 <= std::min(1, B - t); ++r1) {
                    ChromaBits bits;
                    bits.lightness = lightness, bits.t[0] = t, bits.residual[0] = B - t - r1,
                    bits.residual[1] = r1;
                    const std::string split = std::to_string(t) + "+" + std::to_string(B - t - r1) +
                                              "+" + std::to_string(r1);
                    keep(average("manifold-image" + suffix, split, B, lightness + B,
                                 [&](const std::string& c, size_t i) {
                                     return decodeChroma(encodeChroma(photos[i].rgb, *coders[c],
                                                                      bits, photos[i].mask, 2),
                                                         *coders[c], 2);
                                 }));
                    if (lightness) continue;
                    std::map<std::string, ChromaRanges> ranges;
                    for (const std::string& c : classes)
                        ranges[c] =
                            fitChromaRanges(trainImages[c], trainMasks[c], *coders[c], bits, 2);
                    keep(
                        average("manifold-class", split, B, B, [&](const std::string& c, size_t i) {
                            return decodeChroma(
                                encodeChroma(photos[i].rgb, *coders[c], bits, {}, 2, &ranges[c]),
                                *coders[c], 2);
                        }));
                    std::map<std::string, ConditionalCodebooks> books;
                    for (const std::string& c : classes)
                        books[c] =
                            fitChromaCodebooks(trainImages[c], trainMasks[c], *coders[c], bits, 2);
                    keep(average(
                        "manifold-trained", split, B, B, [&](const std::string& c, size_t i) {
                            return decodeChroma(
                                encodeChromaTrained(photos[i].rgb, *coders[c], bits, books[c], 2),
                                *coders[c], 2);
                        }));
                }
            for (int a = 0; a <= B; ++a) {
                const std::string split = std::to_string(a) + "+" + std::to_string(B - a);
                keep(average("cielab-image" + suffix, split, B, lightness + B,
                             [&](const std::string&, size_t i) {
                                 return quantizeLabChroma(photos[i].rgb, lightness, a, B - a,
                                                          photos[i].mask, 2);
                             }));
                if (lightness) continue;
                const LabRanges icc = labEncodingRanges();
                keep(average("cielab-icc", split, B, B, [&](const std::string&, size_t i) {
                    return quantizeLabChroma(photos[i].rgb, 0, a, B - a, {}, 2, &icc);
                }));
                keep(average("cielab-class", split, B, B, [&](const std::string& c, size_t i) {
                    return quantizeLabChroma(photos[i].rgb, 0, a, B - a, {}, 2, &labRanges[c]);
                }));
                if (a == 0) continue;
                std::map<std::string, ConditionalCodebooks> books;
                for (const std::string& c : classes)
                    books[c] = fitLabCodebooks(trainImages[c], trainMasks[c], a, B - a, 2);
                keep(average("cielab-trained", split, B, B, [&](const std::string& c, size_t i) {
                    return quantizeLabTrained(photos[i].rgb, books[c], 2);
                }));
            }
        }
    }
    for (int b = 1; b <= (opt.smoke ? 4 : 8); ++b)
        keep(average("srgb", std::to_string(b) + "+" + std::to_string(b) + "+" + std::to_string(b),
                     3 * b, 3 * b, [&](const std::string&, size_t i) {
                         return quantizeSrgb(photos[i].rgb, b, 2);
                     }));

    std::filesystem::create_directories(opt.outDir);
    const std::string base = opt.outDir + "/compression_rd";
    {
        std::ofstream csv(base + ".csv");
        csv << "method,chroma_bits,total_bits,allocation,mean_de00,psnr_db,mpixel_per_s,best\n";
        for (const Run& r : runs) {
            const Run& b = best[{r.method, r.chromaBits}];
            csv << r.method << "," << r.chromaBits << "," << r.totalBits << "," << r.allocation
                << "," << r.meanDeltaE << "," << r.psnr << "," << r.mpixPerSecond << ","
                << (b.allocation == r.allocation ? 1 : 0) << "\n";
        }
    }
    {
        // The curves' points only, one method after another, so each curve is one unbroken line.
        std::ofstream csv(base + "_best.csv");
        csv << "method,chroma_bits,total_bits,allocation,mean_de00,psnr_db,mpixel_per_s\n";
        for (const auto& [key, r] : best)
            csv << r.method << "," << r.chromaBits << "," << r.totalBits << "," << r.allocation
                << "," << r.meanDeltaE << "," << r.psnr << "," << r.mpixPerSecond << "\n";
    }
    std::printf("%-28s %6s %6s %-10s %9s %8s\n", "method", "chroma", "total", "split", "mean dE00",
                "PSNR");
    for (const auto& [key, r] : best)
        std::printf("%-28s %6d %6d %-10s %9.3f %8.2f\n", r.method.c_str(), r.chromaBits,
                    r.totalBits, r.allocation.c_str(), r.meanDeltaE, r.psnr);
    std::ostringstream gp;
    auto curve = [&](const std::string& method, int xcol, int pt, const std::string& title) {
        return "'" + base + "_best.csv' skip 1 using ((strcol(1) eq '" + method + "') ? $" +
               std::to_string(xcol) + " : 1/0):5 with linespoints pt " + std::to_string(pt) +
               " title '" + title + "'";
    };
    gp << "set terminal pngcairo size 1560,480 font ',10'\nset output '" << base
       << ".png'\nset datafile separator ','\n"
       << "set multiplot layout 1,3 title 'Chroma compression: " << tested
       << " class photographs coded with SOM 1D manifolds of other photographs'\n"
       << "set grid\nset logscale y\nset yrange [0.1:40]\nset key top right font ',9'\n"
       << "set title 'No side information: class coders'\n"
       << "set xlabel 'chroma bits per pixel (lightness kept)'\nset ylabel 'mean CIEDE2000 (opaque "
          "pixels)'\n"
       << "plot " << curve("manifold-trained", 2, 7, "manifold, trained codebooks") << ", "
       << curve("cielab-trained", 2, 5, "CIELAB, trained codebooks") << ", "
       << curve("manifold-class", 2, 6, "manifold, class ranges") << ", "
       << curve("cielab-class", 2, 4, "CIELAB, class ranges") << ", "
       << curve("cielab-icc", 2, 8, "CIELAB, [-128, 127] (ICC 8-bit)") << "\n"
       << "set title 'With per-image ranges (side information)'\n"
       << "plot " << curve("manifold-image", 2, 7, "manifold, image ranges") << ", "
       << curve("cielab-image", 2, 5, "CIELAB, image ranges") << ", "
       << curve("manifold-trained", 2, 6, "manifold, trained codebooks (no side info)") << "\n"
       << "set title 'All bits, against sRGB'\n"
       << "set xlabel 'bits per pixel (lightness 8 bits where separate)'\nset ylabel 'mean "
          "CIEDE2000'\n"
       << "plot " << curve("manifold-image-L8", 3, 7, "manifold + L 8 bits") << ", "
       << curve("cielab-image-L8", 3, 5, "CIELAB + L 8 bits") << ", "
       << curve("srgb", 3, 9, "uniform sRGB") << "\n"
       << "unset multiplot\n";
    std::ofstream(base + ".gp") << gp.str();
    const int rc = std::system(("gnuplot '" + base + ".gp' 2>/dev/null").c_str());
    if (rc == 0) {
        std::filesystem::remove(base + ".gp");
        std::printf("compression sweep: %s.csv, %s.png\n", base.c_str(), base.c_str());
        return 0;
    }
    // A script error leaves a PNG with the panels before it: no half picture in a report, and a
    // failing exit so that the smoke run catches a broken script (the .gp is kept to debug it).
    std::filesystem::remove(base + ".png");
    std::fprintf(stderr, "compression sweep: gnuplot failed on %s.gp; wrote %s.csv only\n",
                 base.c_str(), base.c_str());
    return 1;
}
