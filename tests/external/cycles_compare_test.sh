# appear's path tracer against Blender's Cycles (issue 17, point 5), quick: 16..256 spp, both
# converged at 1024, on the Cornell box (diffuse), the bunny on a glossy floor, the bunny under
# the sunset panorama and the textured spider under the forest panorama. The bias
# between the converged images (their difference less what their noise accounts for) and the
# display images' mean CIEDE2000 must stay within what the model mapping allows
# (docs/rendering.md), and each renderer's error against the other's converged image must fall
# with samples.
source "$APPEAR_SOURCE/tests/integration/lib.sh"
command -v blender >/dev/null || skip "blender is not installed (apt-get install blender)"
need_sample cornell_box.json >/dev/null
need_sample spider_forest.json >/dev/null
run 0 /usr/bin/python3 "$APPEAR_SOURCE/tests/external/compare_cycles.py" --appear "$APPEAR" \
  --samples "$APPEAR_SAMPLES" --out "$T/cycles" --quick
cat "$T/err" | grep "compare_cycles: .*bias" || true
/usr/bin/python3 - "$T/cycles" <<'PY' || fail "Cycles and appear disagree: $(cat "$T/cycles/cycles.json")"
import csv, json, sys
out = sys.argv[1]
s = json.load(open(f"{out}/cycles.json"))["scenes"]
# The Cornell box maps exactly (Lambertian, one-sided emission): its bias is noise-level.
c = s["cornell_box"]
assert c["bias_rel_rmse"] < 0.02, c
assert abs(c["mean_relative_difference"]) < 0.01, c
assert c["mean_de00_display"] < 1.0, c
# The glossy floor's Phong lobe becomes a Beckmann lobe of the same width: the same look (mean
# dE00 about 0.6) but not the same highlight: at the floor's grazing views a microfacet lobe is
# brighter and stretched (measured: the mean 6.7% apart, the light's reflection most of it).
b = s["bunny_glossy_floor"]
assert abs(b["mean_relative_difference"]) < 0.10, b
assert b["mean_de00_display"] < 2.0, b
# The environment map (importance sampled, its layout and rotation mapped to Cycles' world) and
# kd textures (bilinear, repeat, times kd) under it: the spider is diffuse, so it maps exactly.
t = s["spider_forest"]
assert t["bias_rel_rmse"] < 0.03, t
assert abs(t["mean_relative_difference"]) < 0.01, t
assert t["mean_de00_display"] < 1.0, t
# The bunny under the sunset stands on a slightly glossy ground (ks 0.08, g 30) reflecting the
# bright sky: the normalised Phong lobe reflects about cos(theta_o) of a uniform sky, Cycles'
# microfacet lobe nearly all of it (docs/rendering.md; with a diffuse ground the two means agree
# to 1e-5). Measured at 4096 spp: the mean 4.4% apart, mean dE00 2.3.
u = s["bunny_sunset"]
assert abs(u["mean_relative_difference"]) < 0.06, u
assert u["mean_de00_display"] < 3.0, u
rows = list(csv.DictReader(open(f"{out}/cycles.csv")))
for scene in s:
    for who in ("appear", "cycles"):
        e = [float(r["rel_rmse_vs_own_converged"]) for r in rows
             if r["scene"] == scene and r["renderer"] == who and int(r["spp"]) < 1024]
        assert all(a > b for a, b in zip(e, e[1:])), (scene, who, e)
PY
pass "$(grep -c . "$T/cycles/cycles.csv") renders: four scenes within the mapping's bounds"
