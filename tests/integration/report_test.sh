# scripts/report --quick: every section runs the shipped verbs (or says why it cannot), the
# page's pictures exist and open in the real iinfo, and what it measured holds.
source "$(dirname "$0")/lib.sh"
: "${APPEAR_SOURCE:?}" "${APPEAR_BUILD:?}"
report() { python3 "$APPEAR_SOURCE/scripts/report" --build "$APPEAR_BUILD" "$@"; }

run 2 report --only nosuch --out "$T/r0"
stderr_has "no section nosuch"
touch "$T/file"
run 1 report --out "$T/file/report"
stderr_has "$T/file/report"
pass "bad options and an unwritable report folder are refused with the reason"

# Sweep results without their data files (a partial scripts/bench run): no link may dangle.
mkdir "$T/partial-bench"
oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -d uint8 -o "$T/partial-bench/sweep_x.png"
run 0 report --only bench --out "$T/rb" --bench "$T/partial-bench"
python3 -c "
import re, os
html = open('$T/rb/index.html').read()
refs = set(re.findall(r'(?:src|href)=\"([^\"#]+)\"', html))
missing = [r for r in refs if not os.path.exists(os.path.join('$T/rb', r))]
assert 'sweep_x.png' in ' '.join(refs) and not missing, (refs, missing)" \
  || fail "a partial bench folder gave dangling links"
pass "a partial bench folder links only what exists"

run 0 report --quick --out "$T/report" --bench "$T/no-bench"
stdout_has "$T/report/index.html"
[[ -f "$T/report/index.html" && -f "$T/report/report.json" ]] || fail "report files missing"
status() { json_get "$T/report/report.json" "['sections']['$1']['status']"; }
[[ $(status bench) == skipped ]] || fail "the bench section ran without sweep results"
grep -q "class=fail" "$T/report/index.html" && fail "a section failed: $(grep -o 'class=fail[^<]*' "$T/report/index.html" | head -3)"
# The colour checks are the unit tests, run by the report: all pass, values as published.
python3 -c "
import json; d = json.load(open('$T/report/report.json'))['sections']['checks']
assert d['failed'] == 0 and d['tests'] >= 10, d
assert d['pairs'] == 34 and d['max_error'] <= 1e-4 and d['max_rel_error'] <= 1e-6, d" || fail "checks"
# Every picture the page shows exists and opens in iinfo; every link resolves.
python3 -c "
import re, os, sys
html = open('$T/report/index.html').read()
refs = set(re.findall(r'(?:src|href)=\"([^\"#]+)\"', html))
missing = [r for r in refs if not os.path.exists(os.path.join('$T/report', r))]
assert not missing, missing
print('\n'.join(os.path.join('$T/report', r) for r in refs if r.endswith(('.png', '.exr'))))" \
  > "$T/images" || fail "the page links files that are not there"
while read -r img; do iinfo "$img" >/dev/null || fail "iinfo cannot open $img"; done < "$T/images"

if [[ $(status samples) == ok ]]; then
  [[ $(wc -l < "$T/images") -ge 30 ]] || fail "expected pictures, found $(wc -l < "$T/images")"
  grep -q "tuxpaint-stamps-default" "$T/report/index.html" || fail "samples table"
  grep -q "GPL-2.0-or-later" "$T/report/index.html" || fail "licences"
  for s in diff manifolds ocio balance subspace rendering radiance; do
    [[ $(status $s) == ok ]] || fail "section $s: $(status $s)"
  done
  python3 -c "
import json, math; s = json.load(open('$T/report/report.json'))['sections']
rows = s['manifolds']['manifolds']
classes = {r['class'] for r in rows}
assert len(classes) >= 2, classes
for r in rows: assert all(math.isfinite(r[k]) for k in ('coverage_mean', 'coverage_p95', 'turning_angle_deg', 'density_spearman')), r
for c in classes:  # the thesis's finding: the SOM curve covers the class better than PCA's line
    cov = {r['method']: r['coverage_mean'] for r in rows if r['class'] == c and r['dim'] == 1}
    assert cov['som'] < cov['pca'], (c, cov)
for p in s['ocio']['photos']:  # the stock ocioconvert's baked look matches the exact one
    assert p['mean'] < 0.1 and p['max'] < 3, p
assert s['diff']['mean'] > 1, s['diff']  # a visible cast is measured as one
med = {m['method']: m['median'] for m in s['balance']['spectral']['skin']}
assert med['on-manifold'] < med['grey-world (mask)'], med  # the on-manifold assumption on skin
f = s['rendering']['frames']  # every method rendered the Cornell box, at real speed
assert {'Cornell box: direct light', 'Cornell box: path traced', 'Cornell box: one-bounce gather'} <= set(f), f
assert all(x['mrays_per_second'] > 0.1 for x in f.values()), f
assert 'cycles' in s['rendering'], s['rendering']  # shown, or why not
r = s['radiance']  # prc sees the glossy bounce ic leaves out; no pixel without a cache
assert r['prc']['mean_de00_vs_gather'] < r['ic']['mean_de00_vs_gather'], r
assert r['prc']['caches']['pixels_without_cache'] == 0, r['prc']
v = s['subspace']['variance_explained']
assert v[0]['m'] == 1 and 0 < v[0]['colour'] < v[-1]['colour'] <= 1 + 1e-9, v" \
    || fail "figures: $(head -c 600 "$T/report/report.json")"
fi
pass "report with $(wc -l < "$T/images") pictures, all readable by iinfo; figures hold"
