"""The accuracy-vs-time sweeps and benchmarks as scripts/bench wrote them (CSV, JSON, plots)."""

import os
import shutil

from .context import SectionSkipped
from .page import esc, figure


def run(ctx):
    if not os.path.isdir(ctx.bench_dir):
        raise SectionSkipped(f"no sweep results in {ctx.bench_dir}: run scripts/bench (scripts/"
                             "demo does)")
    listed, html = [], ""
    for name in sorted(os.listdir(ctx.bench_dir)):
        if os.path.splitext(name)[1] not in (".png", ".csv", ".json"):
            continue
        dst = ctx.path(name)
        shutil.copyfile(os.path.join(ctx.bench_dir, name), dst)
        listed.append(name)
        stem = os.path.splitext(name)[0]
        if name.endswith(".png"):
            # Its data only where scripts/bench wrote them (a link must never dangle).
            has_csv = os.path.exists(os.path.join(ctx.bench_dir, stem + ".csv"))
            csv = f' (<a href="{esc(ctx.rel(ctx.path(stem + ".csv")))}">CSV</a>)' if has_csv else ""
            html += figure(ctx.rel(dst), f"{esc(stem)}{csv}", "wide") + "\n"
    ctx.numbers = {"files": listed}
    return (f"<p>{len(listed)} files of <code>scripts/bench</code> from {esc(ctx.bench_dir)}: "
            "error against a reference as a function of time, one curve per method.</p>\n" + html)
