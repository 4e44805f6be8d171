"""The manifold image filters (thesis §7.4.2): white balance by the on-manifold assumption
against the classic methods, on spectral ground truth and on real photographs with known casts,
with a before/after picture; compression in manifold coordinates; recolouring suggestions and
stylization. Everything through `appear wb`, `wb evaluate`, `compress`, `suggest`, `stylize`."""

import math
import os
import shutil

from .page import bar_chart, esc, figure, table, thumbs

HIGHLIGHT = ("on-manifold", "on-manifold + prior", "grey-world (mask)")


def stats_table(methods):
    rows = [[esc(m["method"])] + [f"{m[k]:.2f}" for k in
                                  ("mean", "median", "trimean", "best25", "worst25", "max")]
            for m in methods]
    bars = [(m["method"], m["median"]) for m in methods]
    return (table(["method", "mean", "median", "tri-mean", "best 25%", "worst 25%", "max"], rows) +
            "<p>Median angular error (degrees):</p>" + bar_chart(bars, "°", HIGHLIGHT) + "\n")


def median_of(methods, name):
    return next(m["median"] for m in methods if m["method"] == name)


def angle_deg(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    na, nb = math.sqrt(sum(x * x for x in a)), math.sqrt(sum(y * y for y in b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / (na * nb)))))


def calibration(e):
    c = e.get("confidence_calibration")
    if not c:
        return ""
    cal = c["calibration_scenes"]
    return (f"<p>Confidence calibrated on {e['scenes']} scenes of the training reflectances: "
            f"an estimate within {c['good_degrees']:g}° is good ({c['good_estimates']} good, "
            f"{c['bad_estimates']} bad); below {c['threshold']:.3f} (Youden's J "
            f"{c['separation_j']:.2f}) {esc(c['fallback'])} answers instead, "
            f"{100 * cal['fallback_share']:.0f}% of those scenes, their mean "
            f"{cal['mean_on_manifold']:.2f}° → {cal['mean_with_fallback']:.2f}°. The row "
            f"“on-manifold, {esc(c['fallback'])} below …” is that rule on the test scenes "
            "(<code>appear wb</code> uses 0.33, skin's, by default).</p>\n")


def spectral(ctx, spectra):
    scenes = 20 if ctx.quick else 40
    html, illuminants = "", 0
    for label in ("skin",) if ctx.quick else ("skin", "leaf"):
        ctx.progress(f"spectral ground truth: {label}")
        e = ctx.appear("wb", "evaluate", "--spectra", spectra, "--label", label, "--scenes",
                       scenes, "--csv", ctx.path(f"spectral-{label}.csv"))
        illuminants = e["illuminants"]
        ctx.numbers.setdefault("spectral", {})[label] = e["methods"]
        om, gw = median_of(e["methods"], "on-manifold"), median_of(e["methods"],
                                                                     "grey-world (mask)")
        html += (f"<h4>{esc(label)} ({e['train']} train / {e['test']} test reflectances, "
                 f"{e['scenes']} scenes)</h4>\n" + stats_table(e["methods"]) +
                 f"<p>On the class pixels, the on-manifold median is {om / max(gw, 1e-9):.2f}× "
                 f"grey world's ({om:.2f}° against {gw:.2f}°).</p>\n" + calibration(e))
    return ("<h3>White balance on spectral ground truth</h3>\n<p>Camera RGB = Σ reflectance × "
            "illuminant × sensitivity, from psychtoolbox's measured spectra: Vrhel's reflectances "
            "of the class (half train the class manifold under D65, half make the test scenes), "
            f"Nickerson's Munsell chips as backgrounds, Houser's {illuminants} measured "
            "illuminants, the Kodak DCS200's sensitivities (<code>appear wb evaluate</code>). "
            "Angular error of the estimated illuminant, in degrees.</p>\n" + html)


def photographs(ctx, spectra, fruit):
    ctx.progress("photographs with known casts")
    casts = 1 if ctx.quick else 4
    e = ctx.appear("wb", "evaluate", "--spectra", spectra, "--photos", fruit, "--casts", casts,
                   "--csv", ctx.path("photographs.csv"))
    ctx.numbers["photographs"] = e["methods"]
    html = ("<h3>White balance on real photographs with known casts</h3>\n"
            f"<p><code>appear wb evaluate --photos</code>: {len(e['test'])} tuxpaint fruit "
            f"photographs (the odd-numbered; the even-numbered {len(e['train'])} train the fruit "
            f"SOM 1D manifold), each under {casts} casts drawn from Houser's illuminants seen by "
            f"the DCS200, the alpha as class mask: {e['scenes']} estimates per method. "
            "“+ prior” adds the DCS200's blackbody locus.</p>\n" + stats_table(e["methods"]))
    return html, e


def cast_photo(ctx, photo, cast, stem):
    """The photograph as stored and under `cast` (linear RGB multipliers), as 8-bit sRGB files."""
    original, cast_png = ctx.path(stem + "-original.png"), ctx.path(stem + "-cast.png")
    ctx.tool("oiiotool", photo, "-o", original)
    ctx.tool("oiiotool", photo, "--colorconvert", "sRGB", "linear", "--mulc",
             ",".join(f"{c:.6f}" for c in cast) + ",1", "--colorconvert", "linear", "sRGB",
             "-d", "uint8", "-o", cast_png)
    return original, cast_png


def before_after(ctx, e, cmf):
    """One tested photograph under one of the evaluation's casts, balanced by `appear wb`."""
    photo = e["test"][len(e["test"]) // 2]
    cast = e["casts"][len(e["casts"]) // 3]
    luminance = 0.2126 * cast[0] + 0.7152 * cast[1] + 0.0722 * cast[2]
    cast = [c / luminance for c in cast]
    stem = os.path.splitext(os.path.basename(photo))[0]
    original, cast_png = cast_photo(ctx, photo, cast, "before-after")
    shown, rows = [figure(ctx.rel(original), "original"),
                   figure(ctx.rel(cast_png), "with the cast")], []
    for name, args, caption in (
            ("on_manifold", ["--class", cmf], "on-manifold"),
            ("on_manifold_locus", ["--class", cmf, "--prior", "locus"], "on-manifold + locus"),
            ("grey_world", ["--method", "grey-world"], "grey world")):
        out = ctx.path(name + ".png")
        r = ctx.appear("wb", cast_png, *args, "-o", out)["images"][0]
        err = angle_deg(r["illuminant"], cast)
        rows.append({"result": name, "error_deg": err, "confidence": r.get("confidence")})
        shown.append(figure(ctx.rel(out), f"{caption}: {err:.1f}°"))
    ctx.numbers["before_after"] = {"image": os.path.basename(photo), "cast": cast, "rows": rows}
    return (f"<p>{esc(stem)} under the cast ({', '.join(f'{c:.2f}' for c in cast)}), balanced "
            "by <code>appear wb</code> with the fruit manifold of the training photographs "
            "(without a prior, with <code>--prior locus</code>, the Rec.709 light locus) and by "
            "grey world; angular error of each estimate:</p>\n" + thumbs(shown))


def worst_scenes(ctx, e, cmf, count=3):
    """The scenes where `appear wb`'s own row (on-manifold with its fallback) erred most, as
    pictures: the photograph, the cast, what `appear wb` made of it."""
    product = next((m["method"] for m in e["methods"] if m["method"].startswith("on-manifold, ")),
                   None)
    if not product or not e.get("per_scene"):
        return ""
    scenes = sorted(e["per_scene"], key=lambda s: -s["errors"][product])[:count]
    html, rows = "", []
    for i, s in enumerate(scenes):
        stem = os.path.splitext(os.path.basename(s["photo"]))[0]
        original, cast_png = cast_photo(ctx, s["photo"], s["cast"], f"worst-{i}")
        out = ctx.path(f"worst-{i}-balanced.png")
        r = ctx.appear("wb", cast_png, "--class", cmf, "-o", out)["images"][0]
        err = angle_deg(r["illuminant"], s["cast"])
        said = (f"{r['method']}: {r['fallback_reason']}" if r.get("fallback_reason") else
                f"{r['method']}, confidence {r.get('confidence', 0):.2f}")
        rows.append({"photo": stem, "evaluated_deg": s["errors"][product], "wb_deg": err})
        html += thumbs([figure(ctx.rel(original), f"{esc(stem)}: original"),
                        figure(ctx.rel(cast_png), "with the cast"),
                        figure(ctx.rel(out), f"appear wb: {err:.1f}° ({esc(said)})")])
    ctx.numbers["wb_worst"] = rows
    return (f"<h4>The {count} worst scenes of “{esc(product)}”</h4><p>The scenes above where "
            "<code>appear wb --class</code>'s own rule (on-manifold, the fallback below the "
            "threshold) erred most, as a user would see them:</p>\n" + html)


def compression(ctx, cmf, train_list, fruit):
    photo = os.path.join(fruit, "mandarine.png")
    if not os.path.exists(photo):
        return ""
    shown, records = [figure(ctx.rel(ctx.path("compress-original.png")), "original")], {}
    ctx.tool("oiiotool", photo, "-o", ctx.path("compress-original.png"))
    few = ["--t-bits", 4, "--residual-bits", 0]
    for name, extra, caption in (("defaults", [], "the defaults"),
                                 ("trained", ["--train", "@" + train_list] + few,
                                  "codebooks trained on the class, t 4 bits"),
                                 ("image", few, "the image's own ranges, t 4 bits")):
        apc, png = ctx.path(f"compress-{name}.apc"), ctx.path(f"compress-{name}.png")
        r = ctx.appear("compress", photo, "--class", cmf, *extra, "-o", apc)["images"][0]
        ctx.appear("decompress", apc, "-o", png)
        records[name] = {"mean_de00": r["mean_de00"], "bits_per_pixel": r["file_bits_per_pixel"]}
        shown.append(figure(ctx.rel(png), f"{caption}: {r['file_bits_per_pixel']:.2f} bits per "
                            f"pixel, ΔE00 {r['mean_de00']:.2f}"))
    ctx.numbers["compression_example"] = records
    against = ""
    users = os.path.join(ctx.bench_dir, "compress_rd.png")
    if os.path.exists(users):  # tests/bench/compress_rd_bench.sh, in scripts/bench
        for name in ("compress_rd.png", "compress_rd_p95.png", "compress_rd_medians.csv"):
            if os.path.exists(os.path.join(ctx.bench_dir, name)):
                shutil.copyfile(os.path.join(ctx.bench_dir, name), ctx.path(name))
        against = ("<p>Against what users would keep instead: JPEG and WebP through oiiotool, "
                   "PNG, on six held-out fruit photographs (<a href=\"" +
                   esc(ctx.rel(ctx.path("compress_rd_medians.csv"))) + "\">medians</a>). JPEG "
                   "and WebP are smaller at every mean error; the .apc has the lower tail "
                   "(95th percentile) from 2.5 bits per pixel on:</p>\n" +
                   figure(ctx.rel(ctx.path("compress_rd.png")), "", "wide") +
                   figure(ctx.rel(ctx.path("compress_rd_p95.png")), "", "wide"))
    plot = os.path.join(ctx.bench_dir, "compression_rd.png")
    if os.path.exists(plot):
        shutil.copyfile(plot, ctx.path("compression_rd.png"))
        links = []
        for name, words in (("compression_rd_best.csv", "best allocation per rate"),
                            ("compression_rd.csv", "every one")):
            if os.path.exists(os.path.join(ctx.bench_dir, name)):  # only what scripts/bench wrote
                shutil.copyfile(os.path.join(ctx.bench_dir, name), ctx.path(name))
                links.append(f'<a href="{esc(ctx.rel(ctx.path(name)))}">{words}</a>')
        rd = ("<p>Rate-distortion against uniform CIELAB and sRGB (<code>appear_sweep_compression"
              "</code>" + ("; the " + " and ".join(links) if links else "") + "):</p>\n" +
              figure(ctx.rel(ctx.path("compression_rd.png")), "", "wide"))
    else:
        rd = "<p>The rate-distortion curves appear here after <code>scripts/bench</code>.</p>\n"
    return ("<h3>Compression in manifold coordinates</h3>\n<p>Lightness quantised per pixel; "
            "chroma as the manifold position t and a residual, each quantised to a few bits "
            "(per 2x2 block at the defaults), predicted and zstd-compressed "
            "(<code>appear compress</code>, docs/apc.md). mandarine.png (not among the "
            "photographs the manifold and the codebooks were trained on) at the defaults and at "
            "4 chroma bits:</p>\n" + thumbs(shown) + against + rd)


def recolouring(ctx, cmf, fruit):
    apple, lemon = os.path.join(fruit, "apple_red.png"), os.path.join(fruit, "lemon.png")
    if not (os.path.exists(apple) and os.path.exists(lemon)):
        return ""
    suggestions, stylized = ctx.path("suggestions.png"), ctx.path("stylized.png")
    s = ctx.appear("suggest", apple, "--class", cmf, "-n", 8, "--columns", 9, "-o", suggestions)
    ctx.appear("stylize", lemon, "--class", cmf, "--segments", 3, "--variants", 3,
               "-o", stylized)
    ctx.numbers["suggestions"] = s["images"][0]
    return ("<h3>Recolouring suggestions and stylization</h3>\n<p>The apple at 8 equally spaced "
            "positions of the fruit manifold (<code>appear suggest</code>): one similarity of the "
            "chroma plane moves its typical colour to the manifold colour shown under each tile; "
            "lightness, shading and texture are the photograph's own. Below, <code>appear "
            "stylize</code> on the lemon with 3 position bins as segments and seeds 1, 2, 3.</p>\n" +
            figure(ctx.rel(suggestions), "", "wide") + figure(ctx.rel(stylized), "", "wide") + "\n")


def run(ctx):
    spectra = os.path.dirname(ctx.samples.need("sur_vrhel.mat"))
    fruit = ctx.samples.need_folder("stamps/food/fruit/")
    html = spectral(ctx, spectra)
    text, e = photographs(ctx, spectra, fruit)
    train_list = ctx.path("train.txt")
    with open(train_list, "w") as f:
        f.write("\n".join(e["train"]) + "\n")
    cmf = ctx.path("fruit-train.cmf")
    ctx.appear("manifold", "build", "@" + train_list, "--mask", "alpha", "--class", "fruit",
               "-o", cmf)
    return (html + text + before_after(ctx, e, cmf) + worst_scenes(ctx, e, cmf) + compression(ctx, cmf, train_list, fruit) +
            recolouring(ctx, cmf, fruit))
