// Alignment (issue 6, thesis §6.2.1) against known correspondences.
//
// 1. Ground truth of collection alignment: per base photograph (the samples' fruit, fish, birds,
//    insects), a synthetic family of deformed and recoloured versions (makeSyntheticCollection)
//    aligned (a) directly to the reference, (b) through the alignment graph, (c) through the
//    graph without the confidence terms (no curvature factor, no agreement check). End-point
//    error over the reference's object and success rate (mean error below 1% of the canvas).
//    Writes alignment_ground_truth.csv.
//    Then a query (a family member held out of the class) aligned directly, through the class's
//    graph, and through the graph as a .subspace file keeps it (8-bit canvases, flows on 64²):
//    writes query_alignment.csv.
// 2. Accuracy vs time of one pairwise alignment (a neighbour pair of one family, known flow):
//    search window, coarse-to-fine levels and patch size; the exhaustive single-level search is
//    the reference the pyramid is compared with. Writes alignment_sweep.csv/.png.
// 3. The time to build a class end to end (alignment and PCA) for 12, 25 and 50 images, one
//    run each. Writes subspace_build.csv.
// 4. The variance explained by m = 10 / 20 / 30 basis vectors on real classes (the samples'
//    fruit and birds). Writes subspace_variance.csv.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <appear/files/subspace_file.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/query_alignment.h>
#include <appear/subspace/subspace.h>
#include <appear/util/timer.h>
#include "fixtures/alignment_ground_truth.h"

#include "bench_images.h"
#include "sweep.h"

using namespace appear;

int main(int argc, char** argv) {
    const bench::SweepOptions opt = bench::parseSweepOptions(
        argc, argv, "alignment: ground-truth end-point error and accuracy vs time");
    const int size = opt.smoke ? 48 : opt.quick ? 128 : 256;
    const std::vector<std::pair<std::string, std::string>> classes = {
        {"fruit", "stamps/food/fruit"},
        {"fish", "stamps/animals/fish"},
        {"birds", "stamps/animals/birds"},
        {"insects", "stamps/animals/insects"}};
    const size_t useClasses = opt.smoke ? 1 : opt.quick ? 2 : classes.size();
    std::vector<std::pair<std::string, Image>> bases;
    for (size_t c = 0; c < useClasses; ++c) {
        std::vector<Image> photos = bench::benchSampleImages(classes[c].second, 1);
        if (photos.empty()) photos = {bench::benchPhoto(size)};
        bases.emplace_back(classes[c].first, toCanvas(photos[0].view(), CanvasParams{size}));
    }
    std::filesystem::create_directories(opt.outDir);
    SyntheticCollectionParams sp;
    sp.images = opt.smoke ? 4 : opt.quick ? 8 : 12;
    const double success = 0.01 * size;
    std::ofstream gt(opt.outDir + "/alignment_ground_truth.csv");
    gt << "class,variant,images,mean_epe_px,median_epe_px,success_rate,mean_hops,neighbour_"
          "distance_de,end_to_end_distance_de,seconds\n";
    std::printf("%-8s %-26s %9s %9s %8s %5s %6s %6s %7s\n", "class", "variant", "mean EPE",
                "median", "success", "hops", "d(nb)", "d(end)", "time");
    for (const auto& [name, canvas] : bases) {
        const SyntheticCollection truth = makeSyntheticCollection(canvas.view(), sp, 2);
        for (int v = 0; v < 3; ++v) {
            CollectionParams cp;
            cp.indirect = v != 0;
            cp.pair.useCurvature = cp.pair.useAgreement = v != 2;
            const char* label = v == 0   ? "direct"
                                : v == 1 ? "graph (indirect)"
                                         : "graph without confidence";
            Timer t;
            const CollectionAlignment al = alignCollection(truth.labs, cp, 2);
            const double seconds = t.seconds();
            const AlignmentScore s = scoreAlignment(al, truth, success, 2);
            // How the graph routed, and the distances it saw: consecutive members of the family,
            // and its two ends.
            double hops = 0, neighbour = 0;
            const size_t n = truth.labs.size();
            for (size_t i = 0; i < n; ++i)
                hops += double(cp.indirect ? al.graph.pathToReference(int(i)).size() - 1
                                           : int(i) != al.graph.reference) /
                        double(std::max<size_t>(n - 1, 1));
            for (size_t i = 0; i + 1 < n; ++i)
                neighbour += (al.graph.edge[i][i + 1] - cp.epsilon) / double(n - 1);
            const double ends = al.graph.edge[0][n - 1] - cp.epsilon;
            gt << name << "," << label << "," << n << "," << s.mean << "," << s.median << ","
               << s.successRate << "," << hops << "," << neighbour << "," << ends << "," << seconds
               << "\n";
            std::printf("%-8s %-26s %9.2f %9.2f %7.0f%% %5.2f %6.2f %6.2f %6.1fs\n", name.c_str(),
                        label, s.mean, s.median, 100 * s.successRate, hops, neighbour, ends,
                        seconds);
        }
    }
    std::printf("alignment ground truth: %s/alignment_ground_truth.csv\n", opt.outDir.c_str());

    // 1b. A new image (a query to edit) aligned to a class's reference: directly, or through the
    //     class's graph (alignQuery with the training set: one pairwise alignment to the query's
    //     graph neighbour, composed with that image's stored flow). The family's two ends are held
    //     out as queries; the class is the rest.
    {
        std::ofstream qa(opt.outDir + "/query_alignment.csv");
        qa << "class,query,route,path_images,epe_px,seconds\n";
        for (const auto& [name, canvas] : bases) {
            const SyntheticCollection truth = makeSyntheticCollection(canvas.view(), sp, 2);
            const int n = int(truth.labs.size());
            auto rgba = [&](int k) { return memberCanvas(truth, k, 2); };
            std::vector<int> members;
            std::vector<Image> canvases, labs;
            for (int k = 1; k + 1 < n; ++k)
                members.push_back(k), canvases.push_back(rgba(k)),
                    labs.push_back(truth.labs[size_t(k)]);
            const CollectionAlignment al = alignCollection(labs, CollectionParams{}, 2);
            const float white[3] = {1, 1, 1};
            const Subspace sub = buildSubspace(canvases, al, SubspaceParams{}, white, 2);
            const TrainingSet training{canvases, al};
            // The same training set as a .subspace file keeps it: 8-bit canvases, flows on 64².
            files::SubspaceFile file;
            file.subspace = sub, file.training = training;
            for (size_t i = 0; i < canvases.size(); ++i)
                file.record.images.push_back(std::to_string(i));
            file.record.kept = al.kept, file.record.ssim = al.ssim,
            file.record.reference = al.graph.reference;
            const files::SubspaceFile stored =
                files::decodeSubspaceFile(files::encodeSubspaceFile(file), "sweep");
            const int ref = members[size_t(al.graph.reference)];
            for (int q : {0, n - 1}) {
                const Image query = rgba(q);
                const Flow truthFlow =
                    trueFlow(truth.deformation[size_t(ref)], truth.deformation[size_t(q)], 2);
                for (int route = 0; route < 3; ++route) {
                    const TrainingSet* via = route == 0   ? nullptr
                                             : route == 1 ? &training
                                                          : &stored.training;
                    const char* label = route == 0   ? "direct"
                                        : route == 1 ? "graph"
                                                     : "graph (from file)";
                    Timer t;
                    const QueryAlignment r = alignQuery(sub, via, query, CollectionParams{}, 2);
                    const double seconds = t.seconds();
                    const double epe =
                        meanEndPointError(r.toQuery, truthFlow, truth.object[size_t(ref)]);
                    qa << name << "," << q << "," << label << "," << r.path.size() << "," << epe
                       << "," << seconds << "\n";
                    std::printf("%-8s query %2d %-17s through %zu image(s): EPE %.2f px, %.2f s\n",
                                name.c_str(), q, label, r.path.size(), epe, seconds);
                }
            }
        }
        std::printf("query alignment: %s/query_alignment.csv\n", opt.outDir.c_str());
    }

    // Parts 2 and 3 use the fish (textured) when it is there: the apricot is a flat disc whose
    // interior no patch can match (part 1 shows it).
    const Image& pairBase = bases.size() > 1 ? bases[1].second : bases[0].second;
    const std::string pairName = bases.size() > 1 ? bases[1].first : bases[0].first;

    // 4. The variance-explained table on real classes (the thesis's m = 10 / 20 / 30): each
    //    class's photographs aligned and their subspace built, as `appear subspace build` does.
    {
        std::ofstream ve(opt.outDir + "/subspace_variance.csv");
        ve << "class,images,kept,basis_vectors,m,colour,deformation,build_seconds\n";
        const std::vector<std::pair<std::string, std::string>> real =
            opt.smoke ? std::vector<std::pair<std::string, std::string>>{}
            : opt.quick
                ? std::vector<std::pair<std::string, std::string>>{{"fruit", "stamps/food/fruit"}}
                : std::vector<std::pair<std::string, std::string>>{
                      {"fruit", "stamps/food/fruit"}, {"birds", "stamps/animals/birds"}};
        for (const auto& [name, folder] : real) {
            const std::vector<Image> photos = bench::benchSampleImages(folder, opt.quick ? 8 : 64);
            if (photos.size() < 3) continue;
            std::vector<Image> canvases, labs;
            for (const Image& p : photos)
                canvases.push_back(toCanvas(p.view(), CanvasParams{size})),
                    labs.push_back(canvasLab(canvases.back().view(), CanvasParams{size}));
            Timer t;
            const CollectionAlignment al = alignCollection(labs, CollectionParams{}, 2);
            const float white[3] = {1, 1, 1};
            SubspaceParams sp30;
            sp30.basisVectors = 30;
            const Subspace s = buildSubspace(canvases, al, sp30, white, 2);
            const double seconds = t.seconds();
            size_t kept = 0;
            for (bool k : al.kept) kept += k;
            for (int m : {10, 20, 30}) {
                const VarianceExplained v = varianceExplained(s, m);
                ve << name << "," << photos.size() << "," << kept << "," << s.size() << "," << m
                   << "," << v.colour << "," << v.deformation << "," << seconds << "\n";
                std::printf(
                    "%s (%zu photographs, %zu kept): m = %d explains %.1f%% of colour, %.1f%% of "
                    "deformation\n",
                    name.c_str(), photos.size(), kept, m, 100 * v.colour, 100 * v.deformation);
            }
        }
    }

    // 3. A class built end to end: distances, graph, pairwise
    // alignments along the tree, SSIM, PCA, for a family of N versions of the first photograph.
    {
        std::ofstream build(opt.outDir + "/subspace_build.csv");
        build << "images,seconds,basis_vectors,variance_m10_colour,variance_m10_deformation,"
                 "variance_m20_colour,variance_m20_deformation\n";
        const std::vector<int> sizes = opt.smoke   ? std::vector<int>{4}
                                       : opt.quick ? std::vector<int>{8}
                                                   : std::vector<int>{12, 25, 50};
        for (int images : sizes) {
            SyntheticCollectionParams fp;
            fp.images = images;
            const SyntheticCollection family = makeSyntheticCollection(pairBase.view(), fp, 2);
            std::vector<Image> canvases(
                size_t(images),
                pairBase);  // the PCA's colour source: the base's alpha suffices for timing
            Timer t;
            const CollectionAlignment al = alignCollection(family.labs, CollectionParams{}, 2);
            const float white[3] = {1, 1, 1};
            const Subspace s = buildSubspace(canvases, al, SubspaceParams{}, white, 2);
            const double seconds = t.seconds();
            const VarianceExplained v10 = varianceExplained(s, 10), v20 = varianceExplained(s, 20);
            build << images << "," << seconds << "," << s.size() << "," << v10.colour << ","
                  << v10.deformation << "," << v20.colour << "," << v20.deformation << "\n";
            std::printf("class of %d images built end to end in %.1f s (%d basis vectors)\n",
                        images, seconds, s.size());
        }
    }

    // 2. One neighbour pair with a known flow: what each accuracy knob costs.
    SyntheticCollectionParams pairParams;
    pairParams.images = 2, pairParams.deformation = 0.06, pairParams.hueTurn = 0.15,
    pairParams.lightnessScale = 0.05;
    const SyntheticCollection pair = makeSyntheticCollection(pairBase.view(), pairParams, 2);
    const Flow truthFlow = trueFlow(pair.deformation[0], pair.deformation[1], 2);
    const std::vector<uint8_t>& object = pair.object[0];
    PairwiseParams exhaustiveParams;
    exhaustiveParams.levels = 1;
    const PatchMatch exhaustive =
        matchPatches(pair.labs[0].view(), pair.labs[1].view(), exhaustiveParams, 2);
    bench::Sweep sweep(
        "alignment_sweep",
        "Pairwise alignment (" + std::to_string(size) + "^2, " + pairName + "): error vs time",
        "mean end-point error against the true flow (px, object pixels)", opt);
    auto run = [&](const std::string& family, const std::string& variant, const PairwiseParams& p) {
        PairAlignment result;
        sweep.measure(
            family, variant,
            [&] { result = alignPair(pair.labs[1].view(), pair.labs[0].view(), p, 2); },
            [&] { return meanEndPointError(result.ba, truthFlow, object); });
        // Known only after the runs: how far the initial match is from the exhaustive one (the
        // coarse-to-fine error) and from the truth.
        sweep.rowsMutable().back().extra = {
            {"initial_match_vs_exhaustive_px",
             meanEndPointError(result.matchBa.flow, exhaustive.flow, object)},
            {"initial_match_vs_truth_px",
             meanEndPointError(result.matchBa.flow, truthFlow, object)}};
    };
    for (int levels : {1, 2, 3, 4}) {
        PairwiseParams p;
        p.levels = levels;
        run("levels", "levels=" + std::to_string(levels), p);
    }
    for (int r : {20, 40, 60, 80}) {
        PairwiseParams p;
        p.searchRadius = r / 256.0;
        run("window", "r=" + std::to_string(r) + "/256", p);
    }
    for (int l : {2, 4, 8, 12}) {
        PairwiseParams p;
        p.patchRadius = l;
        run("patch", "l=" + std::to_string(l), p);
    }
    for (int refine : {1, 2, 3}) {
        PairwiseParams p;
        p.refineRadius = refine;
        run("refine", "refine=" + std::to_string(refine), p);
    }
    sweep.write();
    return 0;
}
