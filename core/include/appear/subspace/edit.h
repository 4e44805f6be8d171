#pragma once

#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/flow.h>
#include <appear/subspace/pairwise_alignment.h>
#include <appear/subspace/subspace.h>

namespace appear {

// Subspace-constrained editing (thesis §6.3.1): the image vector v of an edited query (its
// colour and deformation on the reference grid, with the user's strokes and moves written in),
// and the closest point of the subspace in the weighted least-squares sense with the prior:
//   min_x Σ_i k_i ‖W(v − mean)_i − Σ_j x_j b_{j,i}‖² + μ Σ_j x_j² / λ_j.
// k: colour samples weigh 1 inside the query's alpha, strokeWeight (thesis 20) on stroke pixels,
// 0 outside the alpha (and 0 off the strokes when colourising); deformation samples weigh a
// Gaussian fall-off around each move's source (σ = falloff of the canvas) over a floor of
// `moveFloor`. The colour and deformation weights are normalised separately to sum to 1 (so
// neither block wins by its sample count); without moves the deformation block is then scaled
// by shapeWeight.
struct EditParams {
    // μ (0: no prior; the minimum-norm solution when the data do not fix x). Its scale follows
    // from the normalised weights: the data term is a weighted mean squared difference (about
    // 1e-4 for a 2% colour error at α = 0.5), and the prior of a typical training image is
    // Σ x²/λ ≈ m. μ = 1e-5 lets a one-σ step cost about as much as a 1% colour error. The thesis
    // gives no value; on the samples' fish, μ = 1e-3 washes every edit out to the mean.
    double prior = 1e-5;
    double strokeWeight = 20;  // thesis
    bool colourise = false;    // colour weight 0 off the strokes (colourising a grey image)
    double falloff = 0.1;      // σ of the moves' weights, fraction of the canvas
    double moveFloor = 0.01;   // deformation weight far from every move (before normalising)
    // Without moves, the weight of the query's own shape against its colour (both blocks
    // normalised to 1 first): small, so that colour strokes can change the shape through the
    // class's correlations (colour and shape locked together, thesis Fig. 6.16); 1 holds it.
    double shapeWeight = 0.05;
    // What the transfer applies. true: the query's own vector plus the change the edit asks of
    // the subspace (editedVector), so what the subspace cannot represent of the query survives
    // and an empty edit gives the query back. false: the guidance itself, the thesis's literal
    // transfer, which replaces the query's colour and shape by their projection (on a class of a
    // few, varied members the projection of a new one is far from it: docs/subspace.md, "Edit
    // quality").
    bool keepResidual = true;
    // How far an edit may take the instance (keepResidual): x within this Mahalanobis distance
    // (Σ (x_j − x₀_j)² / λ_j)^½, in σ, of the query's own projection x₀; a solve that goes
    // farther is drawn back along the line to x₀ onto that boundary. On a class of a few, varied
    // members every direction leads to another member: a wide stroke in a colour none of them
    // has asked for several σ and turned the whole instance into a blend of other members'
    // colours and shapes. 0: no bound.
    double editRadius = 1.0;
    // What the subspace's change leaves of the user's own constraints is applied after it: the
    // strokes' CIELAB residual spread edge-aware from them (spreadStrokeResidual) and the moves'
    // remaining offsets by rigid MLS. The subspace decides
    // what the class ties to an edit; the pixels the user painted and the points they moved end
    // where the user put them. false: the subspace's result alone.
    bool honourConstraints = true;
    // How the strokes' residual reaches the rest of the instance: Affinity interpolates it
    // everywhere along the image's lightness affinities (propagateResidualLevin), Fading spreads
    // it edge-aware and lets it fade away from the strokes (spreadStrokeResidual).
    enum class StrokeSpread { Affinity, Fading };
    StrokeSpread strokeSpread = StrokeSpread::Affinity;
    // With keepResidual and honourConstraints, for colour strokes (no moves): how much the class
    // is trusted is asked of the user's own strokes. Each stroke in turn is left out and
    // predicted from the others with all, half and none of the subspace's change (the residual
    // interpolated as above), and, for an image with alpha, by Levin's colourisation of the image
    // from the strokes alone; the candidate with the smallest mean CIEDE2000 on the left-out
    // strokes makes the edit (ImageEditResult says which). Where the strokes ask for colours the
    // class does not tie together (a hue no member has), the class predicts them worse than the
    // strokes' own interpolation; where they follow the class, it predicts them better. Costs one
    // edit per stroke and candidate; fewer than two strokes: all of the change.
    bool validateChange = true;
    void validate() const;
    std::string toString() const;
};

// A move of the instance: the point `from` (canvas pixels of the query) should go to `to`.
struct PointMove {
    double fromX = 0, fromY = 0, toX = 0, toY = 0;
};

// Moves given in an image's own pixels, on the canvas of `canvasSize` that toCanvas puts it on.
std::vector<PointMove> movesOnCanvas(const std::vector<PointMove>& moves, int width, int height,
                                     int canvasSize);

// The query as the subspace sees it, and what the user asked for, all on the reference grid at
// the subspace's resolution.
struct EditTarget {
    std::vector<float>
        vector;  // 5n: the query's colour (strokes painted in) and deformation (moves applied)
    std::vector<float> weight;  // 5n: k, normalised per block
};

// What an interactive session computes once per query: its image vector and alpha on the
// reference grid, its alignment and that alignment's inverse (to place moves). query: the
// query's canvas (RGBA, canvasSize²); toQuery: its alignment, on the reference grid into the
// query (backward flow, canvas pixels).
struct PreparedQuery {
    std::vector<float> vector, alpha;
    Flow toQuery, fromQuery;
};
PreparedQuery prepareQuery(const Subspace& subspace, const Image& query, const Flow& toQuery,
                           int nthreads = 0);

// strokes: empty, or an RGBA canvas-sized image whose alpha marks the stroke pixels and whose
// colour is the wanted colour (linear). Per edit: the strokes are pulled onto the reference grid,
// the moves placed, the weights set.
EditTarget editTarget(const Subspace& subspace, const PreparedQuery& query, const Image& strokes,
                      const std::vector<PointMove>& moves, const EditParams& params,
                      int nthreads = 0);
// Both steps at once.
EditTarget editTarget(const Subspace& subspace, const Image& query, const Flow& toQuery,
                      const Image& strokes, const std::vector<PointMove>& moves,
                      const EditParams& params, int nthreads = 0);

// The coordinates x (subspace.size() values) of the closest plausible point. Solved from the
// m x m normal equations in double by a complete orthogonal decomposition, so that μ = 0 with too
// few constraints gives the minimum-norm x instead of a failure. Finite for any finite target.
// centre: null, or the query's own projection x₀, from which params.editRadius bounds x.
std::vector<float> solveEdit(const Subspace& subspace, const EditTarget& target,
                             const EditParams& params, const std::vector<float>* centre = nullptr);

// The colour the transfer carries the query to when keepResidual: v + edited − own in the colour
// block, with v the query's own image vector, edited = reconstruct(x) and own = reconstruct(x₀)
// its own projection (solveEdit without strokes or moves); the deformation block likewise. Where
// the query has no colour (alpha 0 on the grid) the colour is edited's.
std::vector<float> editedVector(const Subspace& subspace, const PreparedQuery& query,
                                const std::vector<float>& edited, const std::vector<float>& own);

}  // namespace appear
