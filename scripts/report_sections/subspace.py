"""Shape and colour subspaces (thesis ch. 6): a class built from the samples' fish (one held out
as the query) by `appear subspace build`, its alignment sheet, graph and variance table, edits of
the new fish by a stroke and by a move next to the common approaches, suggestions, an instance
in a larger image, and the alignment sweep's ground-truth tables."""

import json
import os
import re
import shutil

from .page import csv_table, esc, figure, table, thumbs

NOT_FISH = ("lobster", "seahorse", "shrimp")  # not fish in one pose, which the method assumes
QUERY = "stripedfish"
RED = "#f3613f"  # linear (0.9, 0.12, 0.05), sRGB-encoded


def size_of(ctx, path):
    m = re.search(r": +(\d+) x +(\d+),", ctx.tool("iinfo", path))
    return int(m[1]), int(m[2])


def write_strokes(path, points, width):
    with open(path, "w") as f:
        json.dump({"strokes": [{"colour": RED, "width": width, "opacity": 1,
                                "points": points}]}, f)


def build(ctx, fish):
    files = sorted(os.path.join(fish, n) for n in os.listdir(fish)
                   if n.endswith(".png") and os.path.splitext(n)[0] not in NOT_FISH)
    query = next((f for f in files if os.path.basename(f) == QUERY + ".png"), files[-1])
    members = ctx.path("class.txt")
    with open(members, "w") as f:
        f.write("\n".join(p for p in files if p != query) + "\n")
    ctx.progress("aligning the fish")
    model = ctx.path("fish.subspace")
    b = ctx.appear("subspace", "build", "@" + members, "-o", model,
                   "--sheet", ctx.path("alignment.png"))
    info = ctx.appear("subspace", "inspect", model, "--out-dir", ctx.folder("inspect"))
    return query, model, b, info


def edits(ctx, query, model):
    w, h = size_of(ctx, query)
    strokes = ctx.path("strokes.json")
    write_strokes(strokes, [[0.3 * w, 0.5 * h], [0.6 * w, 0.5 * h]], 0.2 * h)
    move = f"{0.08 * w:.0f},{0.45 * h:.0f}:{0.08 * w:.0f},{0.30 * h:.0f}"
    ctx.tool("oiiotool", query, "-o", ctx.path("query.png"))
    ctx.progress("edits and suggestions")
    e1 = ctx.appear("subspace", "edit", query, "--subspace", model, "--strokes", strokes,
                    "--colour-only", "--baseline", "-o", ctx.path("edit-strokes.png"))
    ctx.appear("subspace", "edit", query, "--subspace", model, "--move", move, "--shape-only",
               "--baseline", "-o", ctx.path("edit-move.png"))
    ctx.appear("subspace", "suggest", query, "--subspace", model,
               "-o", ctx.path("suggestions.png"))
    ctx.numbers["query"] = os.path.basename(query)
    ctx.numbers["edit"] = e1["images"][0]
    return ("<h3>Edits of a new fish</h3>\n<p>Colour: a red stroke; the subspace edit (colour "
            "applied, shape kept) against the common approach, an edge-aware spread of the stroke "
            "by the domain transform (Gastal &amp; Oliveira 2011). Shape: one move lifting the "
            f"tail ({move}); the subspace edit (shape applied) against a rigid MLS deformation "
            "(Schaefer et al. 2006) with the same move (<code>appear subspace edit "
            "--baseline</code>).</p>\n" +
            thumbs([figure(ctx.rel(ctx.path(n)), c) for n, c in (
                ("query.png", "query"), ("edit-strokes.png", "subspace edit, stroke"),
                ("edit-strokes-baseline.png", "domain transform"),
                ("edit-move.png", "subspace edit, tail lifted"),
                ("edit-move-baseline.png", "rigid MLS"))]) +
            "<p>Suggestions (colour and shape) along the fewest directions covering 70% of the "
            "variance, on the sphere of the most extreme training fish (<code>appear subspace "
            "suggest</code>):</p>\n" + figure(ctx.rel(ctx.path("suggestions.png")), "", "wide"))


def in_a_photograph(ctx, query, model, fish):
    """The query and the seahorse on a sea gradient; the query recoloured in place by its mask and
    cloned beside itself with a suggested new shape (thesis §6.3.3)."""
    w, h = size_of(ctx, query)
    W, H, qx, qy = 4 * w, 2 * h, w // 4, h // 2
    sea, photo, mask = ctx.path("sea.exr"), ctx.path("photo.png"), ctx.path("photo-mask.png")
    ctx.tool("oiiotool", "--pattern", "fill:top=0.18,0.5,0.75:bottom=0.08,0.2,0.35", f"{W}x{H}",
             3, "--ch", "R,G,B,A=1.0", "-o", sea)
    args = [query, "--origin", f"+{qx}+{qy}", sea, "--over"]
    horse = os.path.join(fish, "seahorse.png")
    if os.path.exists(horse):
        hw, hh = size_of(ctx, horse)
        hx, hy = W - hw - w // 8, max(0, H - hh - h // 8)
        if hx >= 0 and hh <= H:
            args += [horse, "--origin", f"+{hx}+{hy}", "--swap", "--over"]
    ctx.tool("oiiotool", *args, "--ch", "R,G,B", "-d", "uint8", "-o", photo)
    os.remove(sea)
    ctx.tool("oiiotool", query, "--ch", "A", "--create", f"{W}x{H}", 1, "--paste",
             f"+{qx}+{qy}", "-d", "uint8", "-o", mask)
    strokes = ctx.path("photo-strokes.json")
    write_strokes(strokes, [[qx + 0.3 * w, qy + 0.5 * h], [qx + 0.6 * w, qy + 0.5 * h]], 0.2 * h)
    ctx.appear("subspace", "edit", photo, "--mask", mask, "--subspace", model, "--strokes",
               strokes, "--colour-only", "-o", ctx.path("photo-recoloured.png"))
    ctx.appear("subspace", "suggest", photo, "--mask", mask, "--subspace", model, "--what",
               "shape", "--clone", f"{w + w // 4},{-h // 3}", "-o", ctx.path("photo-clone.png"))
    return ("<h3>An instance in a larger image (thesis §6.3.3)</h3>\n<p>The new fish marked by a "
            "mask in a larger image (composed by <code>oiiotool</code> on a gradient with the "
            "seahorse), recoloured in place by the same stroke, and cloned beside itself with "
            "shape suggestions (<code>appear subspace edit PHOTO --mask MASK</code>, <code>appear "
            "subspace suggest PHOTO --mask MASK --clone DX,DY</code>). Pixels away from the "
            "instance are untouched.</p>\n" +
            thumbs([figure(ctx.rel(ctx.path(n)), c) for n, c in (
                ("photo.png", "photograph"), ("photo-mask.png", "mask"),
                ("photo-recoloured.png", "recoloured in place"))]) +
            figure(ctx.rel(ctx.path("photo-clone.png")), "clones with new shapes", "wide") + "\n")


def sweeps(ctx):
    gt = csv_table(os.path.join(ctx.bench_dir, "alignment_ground_truth.csv"))
    if not gt:
        return ("<p>The alignment ground truth and accuracy-vs-time tables appear here after "
                "<code>scripts/bench</code>.</p>\n")
    html = ("<h3>Alignment against known flows</h3>\n<p>Families of deformed and recoloured "
            "versions of one photograph per class, so the true flow is known "
            "(<code>appear_sweep_alignment</code>): mean end-point error (pixels) over the "
            "reference's object, success = mean error under 1% of the canvas; hops = mean path "
            "length in the graph; d(nb), d(end) = image distances of neighbours and of the "
            "family's ends (ΔE).</p>\n" + gt)
    for name, text in (("subspace_build.csv", "A class built end to end:"),
                       ("query_alignment.csv", "A new image aligned to the class: the family's "
                        "two ends held out as queries; end-point error against the true flow:")):
        t = csv_table(os.path.join(ctx.bench_dir, name))
        if t:
            html += f"<p>{text}</p>\n" + t
    return html


def edit_quality(ctx):
    """The edit-quality protocol (tests/bench/edit_quality_bench.sh): the table before and after
    issue 16's fix, and the worst case of each kind as pictures."""
    rows = csv_table(os.path.join(ctx.bench_dir, "edit_quality.csv"))
    if not rows:
        return ("<p>The edit-quality tables (known answers on real classes) appear here after "
                "<code>scripts/bench</code>.</p>\n")
    html = ("<h3>Edit quality against known answers</h3>\n<p>Each member of a class held out "
            "in turn (<code>appear subspace evaluate</code>): recoloured (hue turned 120° and "
            "240°, another member's palette), reshaped (half its own deformation from the class's "
            "reference undone: a real shape the class has not seen) or warped (two Gaussian bumps: "
            "a shape no member shows), then edited back from three stroke discs of its own colours "
            "or three moves; CIEDE2000 to the real member (median and 90th "
            "percentile), under the strokes, the share of colours beyond 10 ΔE00 of the class's "
            "colour manifold, alpha IoU, changed pixels outside the instance, and the tasks each "
            "method won. <i>before</i>: the thesis's literal transfer (the projection replaces "
            "the image); <i>after</i>: the change the edit asks for, strokes and moves "
            "honoured.</p>\n" + rows)
    for cls in ("fish", "fruit"):
        pics = []
        for kind in ("colour", "shape", "warp"):
            src = os.path.join(ctx.bench_dir, f"edit_quality_{cls}", f"worst-{kind}.png")
            if os.path.exists(src):
                dst = ctx.path(f"edit-quality-{cls}-worst-{kind}.png")
                shutil.copyfile(src, dst)
                pics.append(figure(ctx.rel(dst), f"{cls}: the hardest {kind} task for the "
                                   "subspace edit", "wide"))
        if pics:
            html += (f"<p>Worst cases, {cls} (left to right: the start with the strokes or moves, "
                     "the real member, the subspace edit, then the baselines and no edit):</p>\n"
                     + "".join(pics))
    return html


def run(ctx):
    fish = ctx.samples.need_folder("stamps/animals/fish/")
    query, model, b, info = build(ctx, fish)
    names = [os.path.splitext(os.path.basename(i["path"]))[0] for i in b["images"]]
    reference = next(n for n, i in zip(names, b["images"]) if i["reference"])
    variance = info["variance_explained"]
    ctx.numbers = {"class": names, "reference": reference, "build_seconds": b["seconds"],
                   "variance_explained": variance}
    html = (f"<p>{len(names)} photographs of the samples' <code>animals/fish</code> (fish only: "
            f"the {', '.join(NOT_FISH)} left out; the {esc(os.path.basename(query))} held out as "
            "the query) aligned automatically: min-pooled image distances, the alignment graph, "
            "pairwise alignments along its shortest-path tree, then a PCA of colour and "
            f"deformation (<code>appear subspace build</code>): {b['seconds']:.1f} s here; "
            f"reference {esc(reference)}.</p>\n"
            "<p>Alignments (like Fig. 6.12): per image, the input, the reference in its shape "
            "(forward), the input in the reference's shape (backward) over a strip coloured by "
            "SSIM (dark: close to the reference).</p>\n" +
            figure(ctx.rel(ctx.path("alignment.png")), "", "wide") +
            "<p>The alignment graph's shortest-path tree (<code>appear subspace inspect "
            "--out-dir</code>): the reference at the top, each fish joined to the one it was "
            "aligned to.</p>\n" + figure(ctx.rel(ctx.path("inspect", "graph.png")), "", "wide") +
            table(["m", "colour", "deformation"],
                  [[v["m"], f"{100 * v['colour']:.1f}%", f"{100 * v['deformation']:.1f}%"]
                   for v in variance], left=0) +
            f"<p>Variance explained by the first m of {b['basis_vectors']} basis vectors (the "
            "thesis's 87/97/99% and 72/85/93% are for classes of 29 to 72 photographs).</p>\n")
    html += edits(ctx, query, model)
    if not ctx.quick:
        html += in_a_photograph(ctx, query, model, fish)
    return html + edit_quality(ctx) + sweeps(ctx)
