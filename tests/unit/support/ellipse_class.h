#pragma once

// Test support: a class of four textured ellipses that vary in red, aligned and learnt as a
// subspace with its training set (built once), for the subspace filters' tests.

#include <appear/files/subspace_file.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/subspace.h>

#include "textured_lab.h"

namespace appear::test {

constexpr int kEllipseClassSize = 64;

inline const files::SubspaceFile& ellipseClass() {
    constexpr int kSize = kEllipseClassSize;
    static const files::SubspaceFile file = [] {
        Image base = test::texturedRgba(kSize, 9);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double u = (x + 0.5) / kSize - 0.5, v = (y + 0.5) / kSize - 0.5;
                base.at(x, y, 3) = u * u / 0.16 + v * v / 0.1 < 1 ? 1.0f : 0.0f;
            }
        const Image canvas = toCanvas(base.view(), CanvasParams{kSize});
        std::vector<Image> canvases;
        for (int k = 0; k < 4; ++k) {
            Image c = canvas;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x)
                    c.at(x, y, 0) *= float(0.6 + 0.13 * k);  // the class varies in red
            canvases.push_back(std::move(c));
        }
        std::vector<Image> labs;
        for (const Image& c : canvases) labs.push_back(canvasLab(c.view(), CanvasParams{kSize}));
        CollectionParams cp;
        cp.pair.searchRadius = 0.2, cp.distanceSize = 32;
        const CollectionAlignment al = alignCollection(labs, cp, 2);
        files::SubspaceFile f;
        SubspaceParams sp;
        sp.resolution = 8;
        const float white[3] = {1, 1, 1};
        f.subspace = buildSubspace(canvases, al, sp, white, 2);
        f.training = TrainingSet{canvases, al};
        f.record.images = {"a", "b", "c", "d"};
        f.record.kept = al.kept, f.record.ssim = al.ssim, f.record.reference = al.graph.reference,
        f.record.alignment = cp.toString();
        return f;
    }();
    return file;
}

}  // namespace appear::test
