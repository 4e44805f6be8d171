#pragma once

#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>

namespace appear {

// The shape and colour subspace of a class (thesis §6.2.2). Every kept image of the aligned
// collection becomes an image vector of 5n values at n = resolution² pixels of the reference's
// grid: its colour there (linear RGB, the image pulled into the reference's shape, 3n values)
// and its deformation (2n values: where each reference pixel lies in the image, the backward
// flow, in units of the canvas size). Colour where an aligned image is transparent is the mean
// colour of the other images that are opaque there (the background colour where none is). The
// colour block is weighted by α and the deformation block by 1 − α before the PCA (α = 1:
// colour only; α = 0: shape only); the basis lives in that weighted space, and reconstructions
// undo the weights (a block of weight 0 stays at the mean).
struct SubspaceParams {
    int resolution = 32;        // n = resolution² (thesis 32 x 32)
    double colourWeight = 0.5;  // α
    int basisVectors = 20;      // m (thesis); fewer when the class has fewer images
    void validate() const;
    std::string toString() const;
};

struct Subspace {
    int resolution = 32;
    double colourWeight = 0.5;
    int canvasSize = 256;
    float background[3] = {1, 1, 1};
    std::vector<float>
        mean;  // 5n, unweighted: colour block (RGB per pixel) then deformation (dx, dy)
    std::vector<std::vector<float>>
        basis;  // m unit vectors of 5n in the weighted space, by decreasing eigenvalue
    std::vector<double> eigenvalues;  // variance along each basis vector (weighted space)
    double totalVariance = 0;         // of all components, weighted space
    double colourVariance = 0, deformationVariance = 0;  // each block's share of it
    Image reference;                              // the reference canvas (RGBA, canvasSize²)
    std::vector<std::vector<float>> coordinates;  // per training image, its coordinates

    int pixels() const { return resolution * resolution; }
    // The canvas this subspace's images live on (its size and background).
    CanvasParams canvasParams() const {
        CanvasParams c;
        c.size = canvasSize;
        for (int k = 0; k < 3; ++k) c.background[k] = background[k];
        return c;
    }
    int dimension() const { return 5 * pixels(); }
    int size() const { return int(basis.size()); }
    void validate() const;  // sizes consistent, every value finite; throws InputError
};

// Builds the subspace from the class's canvases (toCanvas: RGBA, all canvasSize²) and their
// alignment; only images the alignment kept are used. Throws InputError for fewer than 2 kept
// images (one image spans no direction) or sizes that differ.
Subspace buildSubspace(const std::vector<Image>& canvases, const CollectionAlignment& alignment,
                       const SubspaceParams& params, const float background[3], int nthreads = 0);

// The image vector of one canvas aligned by `backward` (reference grid into the canvas), and
// the alpha of its colour samples (n values), before filling.
std::vector<float> imageVector(const Image& canvas, const Flow& backward, int resolution,
                               std::vector<float>* alpha = nullptr, int nthreads = 0);

// The share of the variance the first m basis vectors explain: of everything, and of the
// colour and the deformation block separately (the thesis's table).
struct VarianceExplained {
    double total = 0, colour = 0, deformation = 0;
};
VarianceExplained varianceExplained(const Subspace& subspace, int m);

// mean + W⁻¹ Σ x_j b_j (x may be shorter than the basis; missing coordinates are 0).
std::vector<float> reconstruct(const Subspace& subspace, const std::vector<float>& x);

}  // namespace appear
