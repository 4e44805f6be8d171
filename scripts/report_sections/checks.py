"""Colour-science checks: the unit tests that compare appear's colour science with published
data (Sharma, Wu & Dalal's CIEDE2000 pairs, Lindbloom's Bradford matrix, dense round trips),
run now, with the values they measured."""

import json

from .page import esc, table, verdict

FILTER = "DeltaE2000.*:Conversions.*:Srgb.*:Adaptation.*"
SHOWN = {  # property -> what it is
    "pairs": "Sharma et al. (2005) pairs",
    "max_error": "max |ΔE00 - published|",
    "rgb_colours": "RGB colours in [-0.5, 16]³",
    "max_rel_error": "max relative round-trip error",
}


def run(ctx):
    binary = ctx.binary("tests/unit/appear_unit_color")
    out = ctx.path("gtest.json")
    ctx.run([binary, f"--gtest_filter={FILTER}", f"--gtest_output=json:{out}"], accept=(0, 1))
    with open(out) as f:
        results = json.load(f)
    rows, numbers = [], {}
    for suite in results["testsuites"]:
        for t in suite["testsuite"]:
            ok = not t.get("failures")
            measured = ", ".join(f"{SHOWN[k]}: {esc(t[k])}" for k in SHOWN if k in t)
            for k in SHOWN:
                if k in t:
                    numbers[k] = float(t[k])
            rows.append([esc(f"{suite['name']}.{t['name']}"), measured, esc(t.get("time", "")),
                         verdict(ok)])
    ctx.numbers = {"tests": len(rows), "failed": results["failures"], **numbers}
    return ("<p>The unit tests that hold appear's colour science to published data, run by this "
            "report (<code>appear_unit_color</code>, its JSON output): "
            f"{len(rows) - results['failures']} of {len(rows)} pass.</p>\n" +
            table(["test", "measured", "time", "result"], rows, left=2))
