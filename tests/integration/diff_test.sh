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
