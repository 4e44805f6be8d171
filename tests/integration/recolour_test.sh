# appear suggest / stylize on real class photographs: a gallery keeps the region's lightness and
# moves it along the manifold; stylization is seeded and leaves transparent pixels and label 0
# alone; bad input is refused cleanly.
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
fruit=$(dirname "$lemon")
"$APPEAR" manifold build "$fruit" --class fruit --dim 1 -o "$T/fruit.cmf" >/dev/null 2>&1
apple="$fruit/apple_red.png"
before=$(sha256sum "$apple")

"$APPEAR" suggest "$apple" --class "$T/fruit.cmf" -n 4 --each -o "$T/gallery.png" --json >"$T/s.json" 2>/dev/null || fail "suggest"
[[ $(json_get "$T/s.json" "['images'][0]['targets']") == "[0.125, 0.375, 0.625, 0.875]" ]] || fail "targets: $(cat "$T/s.json")"
for k in 0 1 2 3; do [[ -s "$T/gallery.$k.png" ]] || fail "no recolouring $k"; done
iinfo "$T/gallery.png" | grep -q "4 channel" || fail "the sheet: $(iinfo "$T/gallery.png")"
# The recolourings differ in colour from the original (that they keep its lightness exactly is
# tests/unit/manifold/recolour_test.cpp's).
oiiotool "$apple" --premult --ch R,G,B -o "$T/a.png"
for k in 0 3; do
  oiiotool "$T/gallery.$k.png" --premult --ch R,G,B -o "$T/g$k.png"
  "$APPEAR" diff "$T/a.png" "$T/g$k.png" --json >"$T/d$k.json" 2>/dev/null || true
done
d0=$(json_get "$T/d0.json" "['delta_e00']['mean']"); d3=$(json_get "$T/d3.json" "['delta_e00']['mean']")
/usr/bin/python3 -c "import sys; sys.exit(0 if $d0 > 2 and $d3 > 2 else 1)" || fail "recolourings too close to the original: $d0 $d3"
pass "suggest: a gallery at 4 positions (mean dE00 to the original $d0 and $d3), every recolouring written"

"$APPEAR" stylize "$apple" "$lemon" --class "$T/fruit.cmf" --seed 5 --out-dir "$T" --suffix .a >/dev/null 2>&1 || fail "stylize"
"$APPEAR" stylize "$apple" "$lemon" --class "$T/fruit.cmf" --seed 5 --out-dir "$T" --suffix .b >/dev/null 2>&1
"$APPEAR" stylize "$apple" --class "$T/fruit.cmf" --seed 6 --out-dir "$T" --suffix .c >/dev/null 2>&1
cmp -s "$T/apple_red.a.png" "$T/apple_red.b.png" || fail "the same seed gave different results"
! cmp -s "$T/apple_red.a.png" "$T/apple_red.c.png" || fail "another seed gave the same result"
"$APPEAR" stylize "$apple" --class "$T/fruit.cmf" --variants 3 -o "$T/variants.png" --json >"$T/v.json" 2>/dev/null
[[ $(json_get "$T/v.json" "['images'][0]['seeds']") == "[1, 2, 3]" ]] || fail "variants: $(cat "$T/v.json")"
# A label image of zeros: nothing is stylized.
mkdir "$T/labels"
w=$(iinfo "$apple" | sed 's/.*: *\([0-9]*\) x *\([0-9]*\).*/\1x\2/')
oiiotool --pattern constant:color=0 "$w" 1 -d uint8 -o "$T/labels/apple_red.png"
"$APPEAR" stylize "$apple" --class "$T/fruit.cmf" --labels "$T/labels" -o "$T/kept.png" >/dev/null 2>&1
"$APPEAR" diff "$apple" "$T/kept.png" --json >"$T/k.json" 2>/dev/null || true
/usr/bin/python3 -c "import sys; sys.exit(0 if $(json_get "$T/k.json" "['delta_e00']['max']") < 0.5 else 1)" || fail "label 0 was stylized"
[[ $(sha256sum "$apple") == "$before" ]] || fail "the input was modified"
pass "stylize: seeded, variants as a sheet, label 0 kept"

mkdir "$T/bad"
run 1 "$APPEAR" suggest "$apple" --class "$T/fruit.cmf" --mask "$T/nomasks" --out-dir "$T/bad"; stderr_has "no mask named apple_red"
# One --mask vocabulary across verbs: the former "all" is refused with the word to use.
run 1 "$APPEAR" suggest "$apple" --class "$T/fruit.cmf" --mask all --out-dir "$T/bad"; stderr_has "say 'none'"
run 0 "$APPEAR" suggest "$apple" --class "$T/fruit.cmf" --mask none -n 2 -o "$T/none.png" --json
read -r w h < <(iinfo "$apple" | sed -E 's/.*: +([0-9]+) x +([0-9]+),.*/\1 \2/')
[[ $(json_get "$T/out" "['images'][0]['region_pixels']") == $((w * h)) ]] \
  || fail "--mask none is not every pixel ($w x $h): $(cat "$T/out")"
run 2 "$APPEAR" suggest "$apple" --class "$T/fruit.cmf" -n 0 --out-dir "$T/bad"
run 1 "$APPEAR" suggest "$apple" --class "$T/missing.cmf" --out-dir "$T/bad"
stderr_has "$T/missing.cmf: no such file"  # a missing input is bad input (exit 1), not usage
cp "$apple" "$T/notcmf.cmf"
run 1 "$APPEAR" suggest "$apple" --class "$T/notcmf.cmf" --out-dir "$T/bad"; stderr_has "$T/notcmf.cmf"
oiiotool --pattern constant:color=0 4x4 1 -d uint8 -o "$T/labels/lemon.png"
run 1 "$APPEAR" stylize "$lemon" --class "$T/fruit.cmf" --labels "$T/labels" --out-dir "$T/bad"; stderr_has "the mask is 4x4"
run 2 "$APPEAR" stylize "$lemon" --class "$T/fruit.cmf" --segments 0 --out-dir "$T/bad"
run 1 "$APPEAR" stylize "$apple" --class "$T/fruit.cmf" -o "$apple"; stderr_has "apple_red.png"
echo junk >"$T/junk.png"
run 1 "$APPEAR" stylize "$T/junk.png" "$lemon" --class "$T/fruit.cmf" --out-dir "$T/bad"; stdout_has "1 of 2 images done, 1 failed"
rm -f "$T/bad/lemon.png"
[[ -z "$(ls -A "$T/bad")" ]] || fail "partial output: $(ls -A "$T/bad")"
[[ $(sha256sum "$apple") == "$before" ]] || fail "the input was modified"
pass "suggest and stylize refuse bad input cleanly"
