# appear wb: a photograph with a known linear cast is corrected and its correction written as CLF
# (applied by stock ociochecklut); the spectral evaluation runs; bad input is refused cleanly.
# (The accuracy figures are in the evaluation, tests/unit/balance and docs; this is the tool.)
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
vrhel=$(need_sample sur_vrhel.mat)
"$APPEAR" manifold build "$lemon" --class lemon --keep 1 -o "$T/lemon.cmf" >/dev/null
oiiotool "$lemon" -d float --colorconvert sRGB linear -o "$T/lin.exr" 2>/dev/null
oiiotool "$T/lin.exr" --mulc 1.3,1,0.6,1 -o "$T/cast.exr"
before=$(sha256sum "$T/cast.exr")
mkdir "$T/result"
# (--min-confidence 0: this one-stamp manifold's confidence, 0.08, is below the calibrated
# threshold, where white patch would answer; the on-manifold path is what is tested here.)
"$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf" --min-confidence 0 --out-dir "$T/result" --clf --json >"$T/wb.json" 2>/dev/null
[[ -s "$T/result/cast.exr" && -s "$T/result/cast.wb.clf" ]] || fail "wb did not write the image and the CLF"
[[ $(sha256sum "$T/cast.exr") == "$before" ]] || fail "the input was modified"
method=$(json_get "$T/wb.json" "['images'][0]['method']")
[[ $method == on-manifold ]] || fail "method $method"
# The CLF applies the reported correction: white under the estimated illuminant becomes grey.
read -r r g b < <(json_get "$T/wb.json" "['images'][0]['illuminant']" | tr -d '[],')
out=$(ociochecklut "$T/result/cast.wb.clf" "$r" "$g" "$b" | tail -1)
/usr/bin/python3 -c "import sys; v=[float(x) for x in '$out'.split()]; sys.exit(0 if max(v)-min(v) < 1e-4 else 1)" ||
  fail "the CLF does not undo the estimated illuminant: $out"
pass "wb corrects a cast photograph and writes a CLF stock OCIO applies"

# The tool's own outputs fit its inputs: the masks `manifold build --masks-out` writes
# (NAME.mask.png) are what `wb --class M.cmf=DIR` finds for NAME.
mkdir "$T/cut"
cp "$T/cast.exr" "$T/cut/lemon.exr"
"$APPEAR" manifold build "$lemon" --class lemon --keep 1 -o "$T/lemon2.cmf" --masks-out "$T/ownmasks" \
  >/dev/null 2>&1 || fail "manifold build --masks-out failed"
[[ -f "$T/ownmasks/lemon.mask.png" ]] || fail "--masks-out wrote: $(ls "$T/ownmasks")"
run 0 "$APPEAR" wb "$T/cut/lemon.exr" --class "$T/lemon.cmf=$T/ownmasks" --min-confidence 0 --out-dir "$T/masked" --json
[[ $(json_get "$T/out" "['images'][0]['method']") == on-manifold ]] || fail "masks: $(cat "$T/out")"
pass "wb takes the masks manifold build --masks-out writes"

# No prior by default (the thesis's search), reported; --prior locus adds the light locus. The
# warm cast (1.3, 1, 0.6) lies near the locus: both find it within a few degrees.
[[ $(json_get "$T/wb.json" "['images'][0]['prior']") == none ]] || fail "prior: $(cat "$T/wb.json")"
"$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf" --min-confidence 0 --prior locus -o "$T/locus.exr" --json >"$T/locus.json" 2>/dev/null
[[ $(json_get "$T/locus.json" "['images'][0]['prior']") == locus ]] || fail "prior locus: $(cat "$T/locus.json")"
for f in wb locus; do
  read -r r g b < <(json_get "$T/$f.json" "['images'][0]['illuminant']" | tr -d '[],')
  /usr/bin/python3 -c "
import math, sys
e = [$r, $g, $b]; c = [1.3, 1.0, 0.6]
cos = sum(a * b for a, b in zip(e, c)) / math.sqrt(sum(a * a for a in e) * sum(b * b for b in c))
deg = math.degrees(math.acos(min(1.0, cos)))
print(f'$f: {deg:.2f} degrees')
sys.exit(0 if deg < 5 else 1)" >>"$T/angles.txt" || fail "$f estimate off the cast: $(cat "$T/angles.txt")"
done
run 2 "$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf" --prior-weight -3 -o "$T/x.exr"
[[ ! -e "$T/x.exr" ]] || fail "a refused run wrote its output"
pass "no prior by default, the light locus with --prior locus ($(tr '\n' ' ' <"$T/angles.txt"))"

"$APPEAR" wb "$T/cast.exr" --method grey-world -o "$T/gw.exr" >/dev/null 2>&1
[[ -s "$T/gw.exr" ]] || fail "grey world wrote nothing"
# No class pixel (a mask folder with an empty mask): the fallback is used and reported.
mkdir "$T/masks"
w=$(iinfo "$T/cast.exr" | sed 's/.*: *\([0-9]*\) x *\([0-9]*\).*/\1x\2/')
oiiotool --pattern constant:color=0 "$w" 1 -d uint8 -o "$T/masks/cast.png"
"$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf=$T/masks" -o "$T/fb.exr" --json >"$T/fb.json" 2>/dev/null
[[ $(json_get "$T/fb.json" "['images'][0]['method']") == white-patch ]] || fail "no fallback: $(cat "$T/fb.json")"
pass "an empty class mask falls back to white patch"

"$APPEAR" wb evaluate --spectra "$(dirname "$vrhel")" --label skin --scenes 6 --csv "$T/eval.csv" >"$T/eval.txt"
grep -q "on-manifold" "$T/eval.txt" || fail "evaluation table: $(cat "$T/eval.txt")"
[[ $(wc -l <"$T/eval.csv") == 11 ]] || fail "evaluation CSV (8 methods, the prior's row, the fallback's): $(cat "$T/eval.csv")"
grep -q "^on-manifold + prior," "$T/eval.csv" || fail "no prior row: $(cat "$T/eval.csv")"
grep -q "^on-manifold, white-patch below " "$T/eval.csv" || fail "no fallback row: $(cat "$T/eval.csv")"
grep -q "confidence calibrated on 6 scenes of the training reflectances" "$T/eval.txt" || fail "no calibration line: $(cat "$T/eval.txt")"
pass "the spectral ground-truth evaluation runs and calibrates the confidence"

# On class photographs with known casts, every scene is listed (photograph, cast, each method's
# error), and the listed errors are the ones the table summarises.
fruit=$(dirname "$(need_sample apple_red.png)")
"$APPEAR" wb evaluate --spectra "$(dirname "$vrhel")" --photos "$fruit" --casts 1 --json >"$T/photos.json" 2>/dev/null \
  || fail "wb evaluate --photos"
python3 -c "
import json, statistics, sys
e = json.load(open(sys.argv[1]))
rows = e['per_scene']
assert len(rows) == e['scenes'] == len(e['test']), (len(rows), e['scenes'])
assert all(r['photo'] in e['test'] and len(r['cast']) == 3 for r in rows)
for m in e['methods']:
    assert abs(statistics.median(r['errors'][m['method']] for r in rows) - m['median']) < 1e-9, m
" "$T/photos.json" || fail "per-scene rows of wb evaluate --photos: $(head -c 600 "$T/photos.json")"
pass "wb evaluate --photos lists every scene with its photograph, cast and errors"

# White balance that knows its limits: a greyscale photograph of the class is no evidence (left
# as it is, the reason said), and below --min-confidence the fallback answers, reporting both.
oiiotool "$T/lin.exr" --ch R,R,R,A --chnames R,G,B,A -o "$T/grey.exr"
"$APPEAR" wb "$T/grey.exr" --class "$T/lemon.cmf" -o "$T/grey-wb.exr" --json >"$T/grey.json" 2>/dev/null || fail "wb of a greyscale image"
json_get "$T/grey.json" "['images'][0]['fallback_reason']" | grep -q "achromatic" || fail "greyscale: $(cat "$T/grey.json")"
idiff -fail 1e-6 "$T/grey.exr" "$T/grey-wb.exr" >/dev/null || fail "the greyscale image was changed"
"$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf" --min-confidence 1 -o "$T/low.exr" --json >"$T/low.json" 2>/dev/null
[[ $(json_get "$T/low.json" "['images'][0]['method']") == white-patch ]] || fail "low confidence: $(cat "$T/low.json")"
json_get "$T/low.json" "['images'][0]['fallback_reason']" | grep -q "low confidence" || fail "no reason: $(cat "$T/low.json")"
pass "a greyscale image is left as it is; below --min-confidence white patch answers, with the reason"

# Bad input: a message naming it, exit 1, nothing written; a bad file among good ones is reported.
mkdir "$T/bad"
run 1 "$APPEAR" wb "$T/cast.exr" --class "$T/missing.cmf" --out-dir "$T/bad"; stderr_has "$T/missing.cmf"
run 1 "$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf=$T/nomasks" --out-dir "$T/bad"; stderr_has "no mask named cast"
run 2 "$APPEAR" wb "$T/cast.exr" --out-dir "$T/bad"; stderr_has "needs at least one --class"
run 1 "$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf=all" --out-dir "$T/bad"; stderr_has "say 'none'"
oiiotool "$T/cast.exr" --ch R,G,B -o "$T/rgb.exr"
run 1 "$APPEAR" wb "$T/rgb.exr" --class "$T/lemon.cmf=alpha" --out-dir "$T/bad"; stderr_has "has no alpha"
: >"$T/plainfile"  # a folder that cannot be made: its parent is a regular file
run 1 "$APPEAR" wb "$T/cast.exr" --class "$T/lemon.cmf" --out-dir "$T/plainfile/d"; stderr_has "cannot create the folder"
run 2 "$APPEAR" wb "$T/cast.exr" --method purple --out-dir "$T/bad"
[[ -z "$(ls -A "$T/bad")" ]] || fail "partial output: $(ls -A "$T/bad")"
echo "junk" >"$T/broken.exr"
run 1 "$APPEAR" wb "$T/cast.exr" "$T/broken.exr" --class "$T/lemon.cmf" --out-dir "$T/bad"
stderr_has "$T/broken.exr"; stdout_has "1 of 2 images done, 1 failed"
run 1 "$APPEAR" wb evaluate --spectra "$T" --label skin; stderr_has "sur_vrhel.mat"
pass "appear wb refuses bad input cleanly"
