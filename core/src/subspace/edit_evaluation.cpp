#include <appear/subspace/edit_evaluation.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <appear/image/draw.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/histogram.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/class_subspace.h>
#include <appear/subspace/colourisation.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/query_alignment.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

namespace appear {

void EditEvaluationParams::validate() const {
    tasks.validate();
    edit.validate();
    colourTransfer.validate();
    alignment.validate();
    subspace.validate();
    classColours.validate();
    density.validate();
    if (colourSamples < 1000) throw InputError("edit evaluation: colour samples must be >= 1000");
    if (!(std::isfinite(quality.implausibleBeyond) && quality.implausibleBeyond > 0))
        throw InputError("edit evaluation: the plausibility threshold must be > 0");
}

namespace {

// The class's colours as the protocol judges plausibility: the members' opaque pixels, a
// histogram in CIELAB, reduced to the manifold the class's own `manifold build` would give.
ManifoldProjector classColourManifold(const std::vector<const Image*>& members,
                                      const EditEvaluationParams& p, int nthreads) {
    Histogram3 histogram(SourceSpace::Lab, 16);
    const int64_t share = std::max<int64_t>(1, p.colourSamples / int64_t(members.size()));
    for (size_t i = 0; i < members.size(); ++i)
        addImageSamples(histogram, members[i]->view(), alphaMask(members[i]->view()), share, 1, i);
    return ManifoldProjector(reduce(compactColors(histogram, p.density), p.classColours, nthreads));
}

// RMS of each training instance's deformation about the mean (canvas units), over all pixels.
double classDeformationRms(const Subspace& s) {
    const int n = s.pixels();
    double sum = 0;
    int64_t count = 0;
    for (const std::vector<float>& x : s.coordinates) {
        const std::vector<float> v = reconstruct(s, x);
        for (int i = 0; i < 2 * n; ++i) {
            const double d = double(v[3 * n + i]) - s.mean[3 * n + i];
            sum += d * d;
        }
        count += n;
    }
    return count > 0 ? std::sqrt(sum / double(count)) : 0.0;
}

// RMS displacement between the applied deformation and the query's own, over the query's
// instance on the reference grid (canvas units).
double deformationChange(const Subspace& s, const Image& startCanvas, const Flow& toQuery,
                         const std::vector<float>& guidance, int nthreads) {
    std::vector<float> alpha;
    const std::vector<float> q = imageVector(startCanvas, toQuery, s.resolution, &alpha, nthreads);
    const int n = s.pixels();
    double sum = 0, weight = 0;
    for (int i = 0; i < n; ++i) {
        const double w = alpha[size_t(i)] >= 0.5f ? 1.0 : 0.0;
        for (int c = 0; c < 2; ++c) {
            const double d = double(guidance[3 * n + 2 * i + c]) - q[3 * n + 2 * i + c];
            sum += w * d * d;
        }
        weight += w;
    }
    return weight > 0 ? std::sqrt(sum / weight) : 0.0;
}

struct MethodResult {
    std::string method;
    Image image;
    double seconds = 0, deformation = NAN;
};

std::vector<MethodResult> runMethods(const EditTask& task, const Subspace& s,
                                     const TrainingSet& training, const EditEvaluationParams& p,
                                     double classRms, int nthreads) {
    std::vector<MethodResult> out;
    Timer timer;
    ImageEdit edit;
    edit.edit = p.edit;
    edit.transfer.colour = p.colourTransfer;
    if (task.kind == EditTaskKind::Colour) {
        edit.strokes = task.strokes;
        edit.transfer.applyShape = false;
    } else {
        edit.moves = task.moves;
        edit.transfer.applyColour = false;
    }
    const ImageEditResult r =
        editImage(s, &training, task.start.view(), edit, p.alignment, nthreads);
    MethodResult sub{kSubspaceEditMethod, r.edited, timer.seconds()};
    if (task.kind == EditTaskKind::Colour && classRms > 0)
        sub.deformation = deformationChange(s, toCanvas(task.start.view(), s.canvasParams()),
                                            r.alignment.toQuery, r.applied, nthreads) /
                          classRms;
    out.push_back(std::move(sub));
    auto run = [&](const char* name, auto&& f) {
        Timer t;
        Image im = f();
        out.push_back({name, std::move(im), t.seconds()});
    };
    if (task.kind == EditTaskKind::Colour) {
        run(kDomainTransformMethod,
            [&] { return propagateStrokes(task.start.view(), task.strokes.view(), {}, nthreads); });
        run(kColourisationMethod,
            [&] { return colouriseLevin(task.start.view(), task.strokes.view(), nthreads); });
    } else {
        run(kRigidMlsMethod, [&] {
            return warpRgbaByFlow(
                task.start.view(),
                rigidMlsFlow(task.start.width(), task.start.height(), task.moves, nthreads),
                nthreads);
        });
    }
    run(kNoEditMethod, [&] { return task.start; });
    return out;
}

// The start with what the user gave drawn on it: the stroke discs, or each move as a line from
// its source (white) to its target (black dot).
Image withInstructions(const EditTask& task) {
    Image im = task.start;
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x)
            if (task.strokes.width() > 0 && task.strokes.at(x, y, 3) >= 0.5f)
                for (int c = 0; c < 4; ++c) im.at(x, y, c) = task.strokes.at(x, y, c);
    const double width = std::max(2.0, 0.015 * std::max(im.width(), im.height()));
    for (const PointMove& m : task.moves) {
        const Point2 line[2] = {{m.fromX, m.fromY}, {m.toX, m.toY}};
        const float white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
        drawPolyline(im.view(), line, width, white);
        drawPolyline(im.view(), std::span<const Point2>(line + 1, 1), 2 * width, black);
    }
    return im;
}

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const size_t k = v.size() / 2;
    return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(std::floor(q * double(v.size()))))];
}

std::vector<EditSummary> summarise(const std::vector<EditRecord>& records) {
    std::vector<EditSummary> rows;
    // Wins: per task (member, label), the method nearest the target.
    std::map<std::pair<size_t, std::string>, std::pair<double, std::string>> best;
    for (const EditRecord& r : records) {
        auto key = std::make_pair(r.member, r.task);
        auto it = best.find(key);
        if (it == best.end() || r.quality.deltaE < it->second.first)
            best[key] = {r.quality.deltaE, r.method};
    }
    for (EditTaskKind kind : {EditTaskKind::Colour, EditTaskKind::Shape, EditTaskKind::Warp}) {
        std::vector<std::string> methods;
        for (const EditRecord& r : records)
            if (r.kind == kind &&
                std::find(methods.begin(), methods.end(), r.method) == methods.end())
                methods.push_back(r.method);
        for (const std::string& method : methods) {
            EditSummary row;
            row.kind = kind, row.method = method;
            std::vector<double> dE, stroke, implausible, iou, deformation;
            for (const EditRecord& r : records) {
                if (r.kind != kind || r.method != method) continue;
                ++row.tasks;
                dE.push_back(r.quality.deltaE), stroke.push_back(r.quality.strokeDeltaE);
                implausible.push_back(r.quality.implausible), iou.push_back(r.quality.alphaIoU);
                deformation.push_back(r.deformation);
                row.outsideChanged = r.quality.outsideChanged < 0
                                         ? -1
                                         : row.outsideChanged + r.quality.outsideChanged;
                row.wins += best[{r.member, r.task}].second == method;
            }
            row.deltaE = median(dE), row.deltaEP90 = quantile(dE, 0.9);
            row.strokeDeltaE = median(stroke), row.alphaIoU = median(iou);
            row.deformation = median(deformation);
            double sum = 0;
            for (double v : implausible) sum += v;
            row.implausible = implausible.empty() ? 0 : sum / double(implausible.size());
            rows.push_back(row);
        }
    }
    return rows;
}

}  // namespace

EditEvaluation evaluateEdits(const std::vector<Image>& members, const EditEvaluationParams& p,
                             int nthreads, const ProgressCallback& progress) {
    p.validate();
    if (members.size() < 3)
        throw InputError("edit evaluation: needs at least 3 members (" +
                         std::to_string(members.size()) +
                         " given): two to build the class from while one is held out");
    for (size_t i = 0; i < members.size(); ++i)
        if (members[i].channels() < 4)
            throw InputError("edit evaluation: member " + std::to_string(i + 1) +
                             " has no alpha to mark the instance");
    EditEvaluation ev;
    ev.members = int(members.size());
    std::map<EditTaskKind, double> worstDeltaE;
    double targetSum = 0;
    for (size_t held = 0; held < members.size(); ++held) {
        if (progress)
            progress(
                double(held) / double(members.size()),
                "held out " + std::to_string(held + 1) + " of " + std::to_string(members.size()));
        std::vector<Image> canvases;
        std::vector<const Image*> others;
        for (size_t i = 0; i < members.size(); ++i)
            if (i != held) {
                canvases.push_back(toCanvas(members[i].view(), p.canvas, nthreads));
                others.push_back(&members[i]);
            }
        ClassSubspace cls =
            buildClassSubspace(canvases, p.canvas, p.alignment, p.subspace, nthreads);
        const TrainingSet training{std::move(canvases), std::move(cls.alignment)};
        const ManifoldProjector colours = classColourManifold(others, p, nthreads);
        const double classRms = classDeformationRms(cls.subspace);
        // The palette task takes the next member's colours (also held out of nothing: its
        // statistics only, as a user's reference photograph would give them).
        // The class shape task undoes part of the held-out member's own deformation from the
        // reference, as the class (built without it) aligns it.
        const Image padded = paddedMember(members[held].view(), p.tasks.padding);
        const QueryAlignment toMember = alignQuery(
            cls.subspace, &training, toCanvas(padded.view(), cls.subspace.canvasParams(), nthreads),
            p.alignment, nthreads);
        const Flow classShape = classShapeWarp(toMember.toQuery, padded.width(), padded.height(),
                                               p.tasks.classShapeShare, nthreads);
        const std::vector<EditTask> tasks =
            makeEditTasks(members[held].view(), p.tasks, held,
                          &members[(held + 1) % members.size()], &classShape);
        targetSum +=
            implausibleShare(tasks.front().target.view(), colours, p.quality.implausibleBeyond);
        for (const EditTask& task : tasks) {
            const std::vector<MethodResult> results =
                runMethods(task, cls.subspace, training, p, classRms, nthreads);
            for (const MethodResult& m : results) {
                EditRecord r;
                r.member = held, r.kind = task.kind, r.task = task.label, r.method = m.method;
                r.quality = measureEdit(task, m.image.view(), colours, p.quality);
                r.deformation = m.deformation, r.seconds = m.seconds;
                ev.records.push_back(r);
            }
            const double subspaceError =
                ev.records[ev.records.size() - results.size()].quality.deltaE;
            auto it = worstDeltaE.find(task.kind);
            if (it != worstDeltaE.end() && it->second >= subspaceError) continue;
            worstDeltaE[task.kind] = subspaceError;
            EditWorstCase worst;
            worst.kind = task.kind, worst.member = held, worst.task = task.label;
            worst.pictures.emplace_back(
                "start and " + std::string(task.kind == EditTaskKind::Colour ? "strokes" : "moves"),
                withInstructions(task));
            worst.pictures.emplace_back("target (the real member)", task.target);
            for (const MethodResult& m : results) worst.pictures.emplace_back(m.method, m.image);
            std::erase_if(ev.worst, [&](const EditWorstCase& w) { return w.kind == task.kind; });
            ev.worst.push_back(std::move(worst));
        }
    }
    ev.targetImplausible = targetSum / double(members.size());
    ev.summary = summarise(ev.records);
    std::sort(ev.worst.begin(), ev.worst.end(),
              [](const EditWorstCase& a, const EditWorstCase& b) { return a.kind < b.kind; });
    if (progress) progress(1.0, "done");
    return ev;
}

}  // namespace appear
