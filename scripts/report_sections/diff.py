"""A CIEDE2000 difference map: a photograph and a copy under a warm cast (von Kries gains made by
the stock oiiotool in linear light), compared by `appear diff`."""

from .page import esc, figure, thumbs

GAINS = (1.0, 0.85, 0.6)  # a tungsten-like warm cast


def run(ctx):
    photo = ctx.samples.need("fruits.jpg")
    original, warm = ctx.path("original.png"), ctx.path("warm.png")
    ctx.tool("oiiotool", photo, "-o", original)
    ctx.tool("oiiotool", photo, "--colorconvert", "sRGB", "linear",
             "--mulc", ",".join(map(str, GAINS)), "--colorconvert", "linear", "sRGB", "-o", warm)
    ctx.appear("diff", original, warm, "-o", ctx.path("delta_e00.exr"))
    d = ctx.appear("diff", original, warm, "-o", ctx.path("delta_e00.png"), "--scale", 20)
    de = d["delta_e00"]
    ctx.numbers = {"image": "fruits.jpg", "mean": de["mean"], "p95": de["p95"], "max": de["max"]}
    return (f"<p><code>appear diff</code> on fruits.jpg and a copy with a warm cast (von Kries "
            f"gains {', '.join(map(str, GAINS))} in linear light, by <code>oiiotool --mulc</code>): "
            f"mean ΔE00 {de['mean']:.2f}, 95th percentile {de['p95']:.2f}, max {de['max']:.2f}. "
            "The map runs from black (0) to pale yellow (≥ 20); raw values in "
            f'<a href="{esc(ctx.rel(ctx.path("delta_e00.exr")))}">delta_e00.exr</a>.</p>\n' +
            thumbs([figure(ctx.rel(original), "original"), figure(ctx.rel(warm), "warm cast"),
                    figure(ctx.rel(ctx.path("delta_e00.png")), "ΔE00 map")]))
