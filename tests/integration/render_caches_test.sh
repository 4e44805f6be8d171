# appear render --method prc | ic | rc (issue 18, point 9) on the samples' Cornell boxes, checked
# with the real OpenImageIO tools: the caches block in the sidecar, the layers summing to the
# beauty, the indirect light close to the gather reference's, the .arc file written on request,
# the same image for any thread count; bad cache options refused with nothing written.
source "$(dirname "$0")/lib.sh"
cornell=$(need_sample cornell_box.json)
glossy=$(need_sample cornell_glossy.json)
R=(--size 64x64 --caches 1024)

for m in prc ic rc; do
  run 0 "$APPEAR" render "$glossy" --method $m "${R[@]}" -o "$T/$m.exr"
  for f in $m.exr $m.png $m.json; do [[ -s "$T/$f" ]] || fail "$m wrote no $f"; done
  [[ $(json_get "$T/$m.json" '["caches"]["count"]') == 1024 ]] || fail "$m: not 1024 caches"
  for k in place fill convolve shade; do
    [[ $(json_get "$T/$m.json" "[\"caches\"][\"seconds\"][\"$k\"] >= 0") == True ]] || fail "$m: no $k time"
  done
  [[ $(json_get "$T/$m.json" '["caches"]["pixels_without_cache"]') == 0 ]] || fail "$m: pixels without a cache"
  [[ $(json_get "$T/$m.json" '["caches"]["bytes_per_cache"] > 0') == True ]] || fail "$m: no memory figure"
done
# The map resolution follows the sharpest lobe: the glossy box's g = 200 needs 64² maps.
stderr_has "1024 caches of 64²"
[[ $(json_get "$T/prc.json" '["caches"]["width"]') == 64 ]] || fail "the glossy box's maps are not 64²"
[[ $(json_get "$T/rc.json" '["caches"]["sh_order"]') == 8 ]] || fail "rc's default order is not 8"
pass "prc, ic and rc write the EXR, the PNG and a sidecar with the caches' timings and memory"

# The parts sum to the beauty; ic has no glossy part, prc and rc have one on the glossy box.
layer() { echo "$1R,$1G,$1B"; }
mean_of() { oiiotool "$1" --ch "$(layer "$2")" --printstats | sed -n "s/.*Avg: *//p" | head -1 | sed "s/ *(float)//"; }
for m in prc ic rc; do
  oiiotool "$T/$m.exr" --ch "$(layer emitted.)" "$T/$m.exr" --ch "$(layer direct.)" --add \
    "$T/$m.exr" --ch "$(layer indirect_diffuse.)" --add "$T/$m.exr" --ch "$(layer indirect_glossy.)" --add \
    --chnames R,G,B -o "$T/sum.exr"
  oiiotool "$T/$m.exr" --ch R,G,B -o "$T/beauty.exr"
  run 0 idiff -fail 0.03 "$T/sum.exr" "$T/beauty.exr"
done
/usr/bin/python3 -c "import sys; assert max(map(float, sys.argv[1].split())) == 0" "$(mean_of "$T/ic.exr" indirect_glossy.)" \
  || fail "ic has glossy light"
for m in prc rc; do
  /usr/bin/python3 -c "import sys; assert min(map(float, sys.argv[1].split())) > 0" "$(mean_of "$T/$m.exr" indirect_glossy.)" \
    || fail "$m has no glossy light on the glossy box"
done
pass "emitted + direct + indirect = beauty; glossy light from prc and rc, none from ic"

# Three bounces through the caches: more indirect light than one, each bounce timed.
run 0 "$APPEAR" render "$cornell" --method prc "${R[@]}" --bounces 3 -o "$T/b3.exr"
[[ $(json_get "$T/b3.json" '["caches"]["bounces"]') == 3 ]] || fail "not 3 cached bounces"
[[ $(json_get "$T/b3.json" '["caches"]["seconds"]["bounces_after_the_first"].__len__()') == 2 ]] \
  || fail "the further bounces are not timed"
run 0 "$APPEAR" render "$cornell" --method prc "${R[@]}" -o "$T/b1.exr"
/usr/bin/python3 - "$(mean_of "$T/b3.exr" indirect_diffuse.)" "$(mean_of "$T/b1.exr" indirect_diffuse.)" <<'PY' \
  || fail "three bounces did not add light: $(mean_of "$T/b3.exr" indirect_diffuse.) vs $(mean_of "$T/b1.exr" indirect_diffuse.)"
import sys
three = [float(v) for v in sys.argv[1].split()]
one = [float(v) for v in sys.argv[2].split()]
assert all(a > 1.2 * b for a, b in zip(three, one)), (three, one)
PY
pass "further bounces iterate over the caches"

# Caches added where the view shows detail (the boxes' edges and silhouettes).
run 0 "$APPEAR" render "$cornell" --method prc "${R[@]}" --densify 300 -o "$T/dn.exr"
added=$(json_get "$T/dn.json" '["caches"]["densified"]')
(( added > 20 && added <= 300 )) || fail "--densify 300 added $added caches"
[[ $(json_get "$T/dn.json" '["caches"]["count"]') == $((1024 + added)) ]] || fail "the count leaves out the added caches"
pass "--densify adds caches where the view turns"

# Close to the gather reference: the indirect light's mean within 10%, the images within a mean
# CIEDE2000 the noise of 4 direct samples per pixel allows.
run 0 "$APPEAR" render "$cornell" --method gather --spp 256 --size 64x64 -o "$T/g.exr"
run 0 "$APPEAR" render "$cornell" --method prc "${R[@]}" -o "$T/p.exr"
/usr/bin/python3 - "$(mean_of "$T/p.exr" indirect_diffuse.)" "$(mean_of "$T/g.exr" indirect_diffuse.)" <<'PY' \
  || fail "prc's indirect light is not the gather's: $(mean_of "$T/p.exr" indirect_diffuse.) vs $(mean_of "$T/g.exr" indirect_diffuse.)"
import sys
p = [float(v) for v in sys.argv[1].split()]
g = [float(v) for v in sys.argv[2].split()]
assert all(abs(a - b) <= 0.10 * b for a, b in zip(p, g)), (p, g)
PY
run 0 "$APPEAR" diff "$T/p.exr" "$T/g.exr" --json
/usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); m=d['delta_e00']['mean']; assert m < 1.5, m" "$T/out" \
  || fail "prc vs gather mean dE00: $(cat "$T/out")"
pass "prc's indirect light matches the gather reference's"

# The same image for any thread count; the caches file on request, with its signature.
run 0 "$APPEAR" render "$cornell" --method prc "${R[@]}" --threads 1 --caches-out -o "$T/t1.exr"
run 0 "$APPEAR" render "$cornell" --method prc "${R[@]}" --threads 2 -o "$T/t2.exr"
run 0 idiff -a "$T/t1.exr" "$T/t2.exr"
[[ -s "$T/t1.arc" ]] || fail "--caches-out wrote no t1.arc"
/usr/bin/python3 - "$T/t1.arc" <<'PY' || fail "t1.arc is not 1024 caches of 32²"
import struct, sys
b = open(sys.argv[1], "rb").read()
assert b[:8] == b"\x89ARC\r\n\x1a\n", b[:8]
version, flags, width, count = struct.unpack("<HHII", b[8:20])
assert (version, flags, width, count) == (1, 0, 32, 1024), (version, flags, width, count)  # diffuse box: 32²
assert len(b) == 20 + count * (104 + width * width * 16) + 4, len(b)
PY
[[ ! -e "$T/t2.arc" ]] || fail "t2.arc written without --caches-out"
pass "one thread and two give the same EXR; --caches-out writes the documented .arc"

# Bad cache options: refused before anything is written, naming the option.
for bad in "--cache-width 24" "--caches 0" "--alpha 0" "--beta 95" "--recursion 9" "--sh-order 30" \
           "--bounces 17" "--fill-light-samples 0"; do
  # shellcheck disable=SC2086
  run 2 "$APPEAR" render "$cornell" --method prc $bad --size 16x16 -o "$T/bad.exr"
  stderr_has "${bad%% *}"
  [[ ! -e "$T/bad.exr" && ! -e "$T/bad.json" ]] || fail "'$bad' left output behind"
done
no_temporaries "$T"
pass "bad cache options are refused with the option named and nothing written"
