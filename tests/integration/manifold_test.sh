# appear manifold end to end on real sample data, checked with the real iinfo and by reading
# the outputs back: build, shards + merge, inspect, palette, family, spectra, colour lists.
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
fruit=$(dirname "$lemon")
ls "$fruit"/apple*.png >"$T/apples.txt"
[[ $(wc -l <"$T/apples.txt") -ge 3 ]] || skip "fewer than three apple stamps"

# Build from a list file (alpha masks): a small, valid .cmf.
run 0 "$APPEAR" manifold build @"$T/apples.txt" --class apple --dim 1 -o "$T/apple.cmf" --json
[[ $(json_get "$T/out" "['kept_colours']") -ge 5 ]] || fail "too few colours kept: $(cat "$T/out")"
bytes=$(stat -c %s "$T/apple.cmf")
(( bytes > 200 && bytes < 4000 )) || fail "apple.cmf is $bytes bytes"
pass "build from a list: $bytes bytes"

# Shards of a folder merge to the histogram of the whole folder.
run 0 "$APPEAR" manifold histogram "$fruit" -o "$T/all.cmh" --samples 200000
for i in 0 1 2; do run 0 "$APPEAR" manifold histogram "$fruit" --shard $i/3 -o "$T/part$i.cmh" --samples 200000; done
run 0 "$APPEAR" manifold merge "$T"/part*.cmh -o "$T/merged.cmh"
/usr/bin/python3 - "$T/all.cmh" "$T/merged.cmh" <<'PY' || fail "merged shards differ from the whole run"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
ca = {c[0]: c[1:] for c in a["cells"]}; cb = {c[0]: c[1:] for c in b["cells"]}
assert ca.keys() == cb.keys(), "different bins"
# Equal up to the order of floating-point additions (images below their share are weighted).
for k in ca:
    for x, y in zip(ca[k], cb[k]): assert abs(x - y) <= 1e-9 * (1 + abs(x)), (k, x, y)
assert a["images"] == b["images"]
PY
pass "3 shards merge to the whole run"

# Every method and dimension from the merged histogram; inspect reports finite quality.
for m in pca mds som; do
  for d in 1 2; do
    run 0 "$APPEAR" manifold build "$T/merged.cmh" --class fruit --method $m --dim $d -o "$T/$m$d.cmf"
    run 0 "$APPEAR" manifold inspect "$T/$m$d.cmf" --histogram "$T/merged.cmh" --strip "$T/$m$d.png" --cube "$T/$m$d-cube.png" --json
    /usr/bin/python3 -c "
import json, math, sys; q = json.load(open('$T/out'))['quality']
assert all(math.isfinite(v) for v in q.values()), q
assert q['coverage_mean_de00'] < 30, q
p = json.load(open('$T/out'))['parameters']
assert isinstance(p['nodes' if '$m' != 'som' else 'h'], int), p   # numbers as numbers
assert all(not isinstance(v, str) or not v.replace('.', '').isdigit() for v in p.values()), p" \
      || fail "$m $d: $(cat "$T/out")"
    iinfo "$T/$m$d.png" | grep -q "$([[ $d == 1 ]] && echo '512 x   64' || echo '256 x  256')" || fail "$m$d strip: $(iinfo "$T/$m$d.png")"
    iinfo "$T/$m$d-cube.png" | grep -q "512 x  512" || fail "$m$d cube picture"
  done
done
pass "pca/mds/som x 1D/2D build and inspect"

# The three reductions side by side, and the projection table's reported error.
run 0 "$APPEAR" manifold inspect "$T/pca1.cmf" "$T/mds1.cmf" "$T/som1.cmf" --histogram "$T/merged.cmh"
[[ $(grep -cE '^(pca|mds|som)1\.cmf' "$T/out") == 3 ]] || fail "side-by-side table: $(cat "$T/out")"
run 0 "$APPEAR" manifold inspect "$T/som1.cmf" --lut 17 --json
/usr/bin/python3 -c "
import json, math; l = json.load(open('$T/out'))['lut']
assert l['size'] == 17 and all(math.isfinite(l[k][s]) for k in ('trilinear', 'tetrahedral') for s in ('mean', 'p95', 'max')), l
assert l['tetrahedral']['mean'] < 5, l" || fail "lut accuracy: $(cat "$T/out")"
pass "side-by-side inspect and LUT accuracy"

# Palettes: GIMP format with n entries, and a swatch image.
run 0 "$APPEAR" manifold palette "$T/som1.cmf" -n 8 -o "$T/p.gpl"
[[ $(head -1 "$T/p.gpl") == "GIMP Palette" ]] || fail "not a GIMP palette"
[[ $(grep -cE '^ *[0-9]+ +[0-9]+ +[0-9]+' "$T/p.gpl") == 8 ]] || fail "palette does not hold 8 colours"
run 0 "$APPEAR" manifold palette "$T/som2.cmf" -n 4 -o "$T/p.png"
iinfo "$T/p.png" | grep -q "192 x  192" || fail "2D swatches: $(iinfo "$T/p.png")"
pass "palettes"

# A colour list.
printf 'name,L,a,b,weight\nx,70,10,60,2\ny,60,20,50,1\nz,50,30,40,1\n' >"$T/list.csv"
run 0 "$APPEAR" manifold build "$T/list.csv" --class list --keep 1 -o "$T/list.cmf"
pass "colour list"

# Measured reflectances under D65 and illuminant A.
vrhel=$(need_sample sur_vrhel.mat)
run 0 "$APPEAR" manifold build "$vrhel" --label '^skin' --class skin --keep 1 -o "$T/skin.cmf" --json
run 0 "$APPEAR" manifold palette "$T/skin.cmf" -n 5 -o "$T/skin.gpl" --json
/usr/bin/python3 -c "
import json; c = json.load(open('$T/out'))['colours']
L = [e['lab'][0] for e in c]
assert 20 < min(L) and max(L) < 90, L          # skin is neither black nor white
assert all(e['lab'][1] > 0 for e in c), c       # and reddish" || fail "skin palette: $(cat "$T/out")"
run 0 "$APPEAR" manifold build "$vrhel" --label '^skin' --class skin-A --keep 1 --illuminant "$(dirname "$vrhel")/spd_CIEA.mat" -o "$T/skinA.cmf"
pass "reflectance manifolds"

# A family over environment maps, and its interpolation.
night=$(need_sample night.exr); w=$(dirname "$night")
run 0 "$APPEAR" manifold family --class sky --method mds --mask none --region top \
  --member 0:"$w/night.exr" --member 0.5:"$w/courtyard.exr" --member 0.75:"$w/sunset.exr" -o "$T/sky.json" --picture "$T/sky.png"
run 0 "$APPEAR" manifold family-at "$T/sky.json" --at 0.6 -o "$T/sky06.cmf"
run 0 "$APPEAR" manifold inspect "$T/sky06.cmf" --json
[[ $(json_get "$T/out" "['class']") == sky ]] || fail "family member class"
iinfo "$T/sky.png" | grep -q "256 x  128" || fail "family picture"
# Beyond the members (t from 0 to 0.75) there is nothing to interpolate: refused, not clamped.
run 2 "$APPEAR" manifold family-at "$T/sky.json" --at 1.5 -o "$T/sky15.cmf"
stderr_has "--at 1.5: outside the family's members, t from 0 to 0.75"
[[ ! -e "$T/sky15.cmf" ]] || fail "family-at wrote a manifold for an out-of-range t"
pass "family"
no_temporaries "$T"

# On orange.jpg the thesis's flood fill alone (--bg-refine 0) takes the orange with the backdrop:
# a background mask that kept too little is said, per image, on stderr and in --json. As
# shipped, the cut keeps the orange (about half of the image), and nothing is said.
orange=$(need_sample orange.jpg)
"$APPEAR" manifold histogram "$orange" --mask background --bg-refine 0 -o "$T/orange.cmh" --json >"$T/oj.json" 2>"$T/oj.err" \
  || fail "histogram of orange.jpg: $(cat "$T/oj.err")"
grep -q "orange.jpg: warning: the background mask kept 7% of the image" "$T/oj.err" || fail "no mask warning: $(cat "$T/oj.err")"
[[ $(json_get "$T/oj.json" "['per_image'][0]['mask_warning']") == *"under 10%"* ]] || fail "no mask_warning in --json: $(cat "$T/oj.json")"
"$APPEAR" manifold histogram "$orange" --mask background -o "$T/orange-cut.cmh" --json >"$T/oc.json" 2>"$T/oc.err" \
  || fail "histogram of orange.jpg with the cut: $(cat "$T/oc.err")"
! grep -q "warning" "$T/oc.err" || fail "a warning although the cut kept the orange: $(cat "$T/oc.err")"
python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))['per_image'][0]
assert 0.35 < 1 - r['removed_fraction'] < 0.7, r  # the orange fills about half of the photo" "$T/oc.json" \
  || fail "the cut did not keep the orange: $(cat "$T/oc.json")"
"$APPEAR" manifold histogram "$orange" --mask none -o "$T/orange-none.cmh" 2>"$T/on.err" >/dev/null || fail "--mask none"
! grep -q "warning" "$T/on.err" || fail "a warning without a background mask: $(cat "$T/on.err")"
pass "orange.jpg: the flood fill alone keeps 7% and says so (stderr and --json); the cut keeps the orange"
