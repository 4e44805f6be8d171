# appear demo writes a report whose pictures open in the real iinfo and whose checks pass.
source "$(dirname "$0")/lib.sh"

run 0 "$APPEAR" demo --out "$T/report" --thumbs 4
stdout_has "$T/report/index.html"
[[ -f "$T/report/index.html" && -f "$T/report/report.json" ]] || fail "report files missing"
grep -q "Colour-science checks" "$T/report/index.html" || fail "no checks section"
grep -q "class=fail" "$T/report/index.html" && fail "a check failed: $(grep -o 'class=fail[^<]*' "$T/report/index.html" | head -3)"
[[ $(json_get "$T/report/report.json" "['color_checks']['sharma_pairs']") == 34 ]] || fail "Sharma pairs"
/usr/bin/python3 -c "
import json; d = json.load(open('$T/report/report.json'))['color_checks']
assert d['sharma_max_error'] <= 1e-4 and d['round_trip_max_rel_error'] <= 1e-6, d" || fail "checks"

shopt -s globstar nullglob
images=("$T"/report/**/*.png "$T"/report/**/*.exr)
if [[ $(json_get "$T/report/report.json" "['samples']['fetched']") == True ]]; then
  [[ ${#images[@]} -ge 10 ]] || fail "expected thumbnails, found ${#images[@]} images"
  grep -q "tuxpaint-stamps-default" "$T/report/index.html" || fail "samples table"
  grep -q "GPL-2.0-or-later" "$T/report/index.html" || fail "licences"
  # Manifolds of at least four real classes; every metric finite; on every class the SOM curve
  # covers the colours better than the PCA line (the thesis's finding).
  /usr/bin/python3 -c "
import json, math; rows = json.load(open('$T/report/report.json'))['manifolds']
classes = {r['class'] for r in rows}
assert len(classes) >= 4, classes
for r in rows: assert all(math.isfinite(r[k]) for k in ('coverage_mean', 'coverage_p95', 'turning_angle_deg', 'density_spearman')), r
for c in classes:
    cov = {r['method']: r['coverage_mean'] for r in rows if r['class'] == c and r['dim'] == 1}
    assert cov['som'] < cov['pca'], (c, cov)" || fail "manifold table: $(json_get "$T/report/report.json" "['manifolds']")"
  ls "$T"/report/manifolds/*.cmf >/dev/null || fail "no manifold files in the report"
fi
for img in "${images[@]}"; do iinfo "$img" >/dev/null || fail "iinfo cannot open $img"; done
pass "report with ${#images[@]} images, all readable by iinfo"
