# appear diff on real photographs, checked with the real OpenImageIO tools.
source "$(dirname "$0")/lib.sh"
fruits=$(need_sample fruits.jpg)
baboon=$(need_sample baboon.jpg)

run 0 "$APPEAR" diff "$fruits" "$fruits" --json
[[ $(json_get "$T/out" "['identical']") == True ]] || fail "identical not reported"
[[ $(json_get "$T/out" "['psnr_db']") == None ]] || fail "psnr of identical images must be null"
[[ $(json_get "$T/out" "['ssim']") == 1.0 ]] || fail "ssim of identical images"

# A known cast made by the real oiiotool: the map and statistics must show it.
oiiotool "$fruits" --mulc 1,0.9,0.8 -o "$T/cast.png"
run 0 "$APPEAR" diff "$fruits" "$T/cast.png" -o "$T/map.exr" --json
mean=$(json_get "$T/out" "['delta_e00']['mean']")
max=$(json_get "$T/out" "['delta_e00']['max']")
/usr/bin/python3 -c "assert 1.0 < $mean < 20 and $max >= $mean" || fail "cast gave mean $mean max $max"
iinfo -v "$T/map.exr" >"$T/info" || fail "iinfo cannot open the map"
grep -q "1 channel" "$T/info" || fail "map should be 1 channel: $(cat "$T/info")"
grep -q "float" "$T/info" || fail "map should be float"
# The map's mean, measured by oiiotool, equals the reported mean.
oiio_mean=$(oiiotool --stats "$T/map.exr" | sed -n 's/.*Stats Avg: *\([0-9.e+-]*\).*/\1/p')
/usr/bin/python3 -c "assert abs($oiio_mean - $mean) < 1e-3 * $mean" || fail "oiiotool mean $oiio_mean vs $mean"
pass "delta E map matches oiiotool's statistics"

run 0 "$APPEAR" diff "$fruits" "$T/cast.png" -o "$T/map.png"
iinfo -v "$T/map.png" | grep -q "3 channel" || fail "false-colour map should be RGB"
run 0 "$APPEAR" diff "$fruits" "$T/cast.png" -o "$T/map.hdr"
iinfo "$T/map.hdr" >/dev/null || fail "hdr map"
pass "false-colour and HDR maps open in iinfo"

run 1 "$APPEAR" diff "$fruits" "$baboon"
stderr_has "sizes differ"
pass "different sizes are bad input"


# Two cut-outs identical when composited, with different colours under the fully transparent
# pixels (issue 15, point 9): by default only covered pixels are compared, and the report says
# so; --alpha ignore compares the stored colours (the old behaviour) and sees the difference.
# EXR keeps the colour stored under alpha 0 as it is (PNG writers may clear it).
oiiotool --pattern checker:width=8:height=8:color1=0:color2=1 64x48 1 -d float -o "$T/a1.exr"
oiiotool "$T/a1.exr" --ch 0,0,0 -o "$T/a3.exr"
oiiotool "$fruits" --resize 64x48 --colorconvert sRGB linear -d float -o "$T/c.exr"
oiiotool "$T/c.exr" --mulc 0.2,0.5,1 -o "$T/d.exr"
oiiotool "$T/c.exr" "$T/a1.exr" --chappend --chnames R,G,B,A -o "$T/cut-a.exr"
oiiotool "$T/c.exr" "$T/a3.exr" --mul "$T/d.exr" "$T/a3.exr" --invert --mul --add \
  "$T/a1.exr" --chappend --chnames R,G,B,A -o "$T/cut-b.exr"
run 0 "$APPEAR" diff "$T/cut-a.exr" "$T/cut-b.exr" --json
[[ $(json_get "$T/out" "['identical']") == True ]] || fail "covered pixels differ: $(cat "$T/out")"
[[ $(json_get "$T/out" "['alpha']") == covered ]] || fail "policy not reported"
[[ $(json_get "$T/out" "['compared_pixels']") == 1536 ]] || fail "half the pixels are covered"
[[ $(json_get "$T/out" "['pixels']") == 3072 ]] || fail "pixel count"
run 0 "$APPEAR" diff "$T/cut-a.exr" "$T/cut-b.exr"
stdout_has "compared   1536 of 3072 pixels (alpha > 0 in either image), composited over linear (0, 0, 0)"
run 0 "$APPEAR" diff "$T/cut-a.exr" "$T/cut-b.exr" --alpha composite --json
[[ $(json_get "$T/out" "['identical']") == True ]] || fail "composited over black they agree"
run 0 "$APPEAR" diff "$T/cut-a.exr" "$T/cut-b.exr" --alpha ignore --json
mean=$(json_get "$T/out" "['delta_e00']['mean']")
/usr/bin/python3 -c "assert $mean > 5" || fail "--alpha ignore should see the colours under alpha 0: $mean"
pass "cut-outs are compared where they are covered, and the report says so"

# A pixel covered in one image only is a difference: over black, a half-covered checker against
# a fully opaque copy differs where the checker is transparent.
oiiotool "$T/c.exr" --ch R,G,B,A=1.0 -o "$T/opaque.exr"
run 0 "$APPEAR" diff "$T/cut-a.exr" "$T/opaque.exr" --json
[[ $(json_get "$T/out" "['compared_pixels']") == 3072 ]] || fail "covered in either counts"
[[ $(json_get "$T/out" "['identical']") == False ]] || fail "coverage differences must show"
run 2 "$APPEAR" diff "$T/cut-a.exr" "$T/cut-b.exr" --background nan,0,0
stderr_has "--background"
pass "coverage differences count, and the background must be finite"
