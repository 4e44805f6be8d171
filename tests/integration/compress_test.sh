# appear compress / decompress on real class photographs: the round trip keeps lightness and
# alpha and costs the CIEDE2000 it reports; fewer bits cost more; the batch frame (shards, jobs,
# never overwriting an input, continuing past a bad file) holds.
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
fruit=$(dirname "$lemon")
"$APPEAR" manifold build "$fruit" --class fruit --dim 1 -o "$T/fruit.cmf" >/dev/null 2>&1
mkdir "$T/in" "$T/apc" "$T/back"
for f in lemon.png banana.png apple_red.png pear.png; do cp "$fruit/$f" "$T/in/"; done
before=$(sha256sum "$T"/in/*)
"$APPEAR" compress "$T/in" --class "$T/fruit.cmf" --t-bits 6 --residual-bits 4 --lightness-bits 10 --out-dir "$T/apc" \
  --json >"$T/c.json" 2>"$T/c.err" || fail "compress: $(cat "$T/c.err")"
[[ $(sha256sum "$T"/in/*) == "$before" ]] || fail "an input was modified"
[[ $(ls "$T/apc" | wc -l) == 4 ]] || fail "expected 4 .apc files: $(ls "$T/apc")"
# 10 bits of lightness per pixel and 6 + 4 bits of chroma per 2x2 block (the default step):
# 12.5 bits before entropy coding.
[[ $(json_get "$T/c.json" "['nominal_bits_per_pixel']") == 12.5 ]] || fail "nominal bits: $(cat "$T/c.json")"
"$APPEAR" decompress "$T/apc" --out-dir "$T/back" --ext .png >/dev/null 2>&1 || fail "decompress"
# Alpha survives (4 channels), and the decoded image differs from the original by what compress
# reported over the opaque pixels: both composited over black (so transparent pixels agree), the
# mean over all pixels is the opaque pixels' mean diluted, never more (plus edge pixels' share).
iinfo "$T/back/lemon.png" | grep -q "4 channel" || fail "alpha lost: $(iinfo "$T/back/lemon.png")"
# round_trip_agrees DECODED REPORTED MAX WHAT: appear diff's mean dE00 of DECODED against the
# lemon, both composited over black, is at most what compress REPORTED (+0.3), and 0 < REPORTED < MAX.
oiiotool "$T/in/lemon.png" --premult --ch R,G,B -o "$T/a.png"
round_trip_agrees() {
  oiiotool "$1" --premult --ch R,G,B -o "$T/decoded.png"
  "$APPEAR" diff "$T/a.png" "$T/decoded.png" --json >"$T/d.json" 2>/dev/null || true
  measured=$(json_get "$T/d.json" "['delta_e00']['mean']")
  /usr/bin/python3 -c "import sys; r,m=$2,$measured; sys.exit(0 if 0 < r < $3 and 0 < m <= r + 0.3 else 1)" ||
    fail "$4: reported $2 over opaque pixels, appear diff says $measured over all"
}
reported=$(/usr/bin/python3 -c "import json; d=json.load(open('$T/c.json')); print([i for i in d['images'] if i['input'].endswith('lemon.png')][0]['mean_de00'])")
round_trip_agrees "$T/back/lemon.png" "$reported" 3 "round trip"
pass "compress/decompress round trip (lemon: reported mean dE00 $reported, appear diff $measured)"

# Fewer bits, more error: 3 bits of position and no residual against 8 + 6.
"$APPEAR" compress "$T/in/lemon.png" --class "$T/fruit.cmf" --t-bits 3 --residual-bits 0 -o "$T/low.apc" --json >"$T/low.json" 2>/dev/null
"$APPEAR" compress "$T/in/lemon.png" --class "$T/fruit.cmf" --t-bits 8 --residual-bits 6 -o "$T/high.apc" --json >"$T/high.json" 2>/dev/null
low=$(json_get "$T/low.json" "['images'][0]['mean_de00']"); high=$(json_get "$T/high.json" "['images'][0]['mean_de00']")
/usr/bin/python3 -c "import sys; sys.exit(0 if $high < $low else 1)" || fail "8+6 bits ($high) not better than 3+0 ($low)"
pass "more bits, less error ($low at 3+0, $high at 8+6)"

# A class coder: codebooks trained on other fruit photographs (none of the inputs), stored in the
# .apc, which then decodes on its own to what compress reported.
mkdir "$T/train"
for f in apple_fuji.png orange.png mandarine.png mango.png apricot.png; do cp "$fruit/$f" "$T/train/"; done
"$APPEAR" compress "$T/in/lemon.png" --class "$T/fruit.cmf" --train "$T/train" --t-bits 4 --residual-bits 2,1 -o "$T/trained.apc" \
  --json >"$T/tr.json" 2>"$T/tr.err" || fail "compress --train: $(cat "$T/tr.err")"
grep -q "trained on 5 photographs" "$T/tr.err" || fail "no training report: $(cat "$T/tr.err")"
grep -q "codebooks trained on the class" "$T/tr.json" || fail "the report does not say the quantisers: $(cat "$T/tr.json")"
"$APPEAR" decompress "$T/trained.apc" -o "$T/trained.png" >/dev/null 2>&1 || fail "decompress a trained .apc"
reported=$(json_get "$T/tr.json" "['images'][0]['mean_de00']")
round_trip_agrees "$T/trained.png" "$reported" 15 "trained round trip"
pass "compress --train stores the class's codebooks; the file decodes on its own (lemon at 7 bits: mean dE00 $reported)"

# Shards split the inputs exactly; --jobs 2 writes the same bytes as --jobs 1.
mkdir "$T/s0" "$T/s1" "$T/j2"
"$APPEAR" compress "$T/in" --class "$T/fruit.cmf" --lightness-bits 10 --out-dir "$T/s0" --shard 0/2 >/dev/null 2>&1
"$APPEAR" compress "$T/in" --class "$T/fruit.cmf" --lightness-bits 10 --out-dir "$T/s1" --shard 1/2 >/dev/null 2>&1
[[ $( (ls "$T/s0"; ls "$T/s1") | sort | tr '\n' ' ') == "$(ls "$T/apc" | sort | tr '\n' ' ')" ]] || fail "shards: $(ls "$T/s0") | $(ls "$T/s1")"
[[ -z $(comm -12 <(ls "$T/s0") <(ls "$T/s1")) ]] || fail "an image in both shards"
"$APPEAR" compress "$T/in" --class "$T/fruit.cmf" --t-bits 6 --residual-bits 4 --lightness-bits 10 --out-dir "$T/j2" --jobs 2 >/dev/null 2>&1
for f in "$T"/apc/*.apc; do cmp -s "$f" "$T/j2/$(basename "$f")" || fail "--jobs 2 differs for $(basename "$f")"; done
pass "--shard i/N covers the inputs once; --jobs 2 gives identical files"

# Never an input overwritten; a bad file among good ones is reported and the rest written.
run 1 "$APPEAR" compress "$T/in/lemon.png" --class "$T/fruit.cmf" -o "$T/in/lemon.png"; stderr_has "lemon.png"
[[ $(sha256sum "$T"/in/*) == "$before" ]] || fail "an input was overwritten"
mkdir "$T/mixed" "$T/mixed-out"
cp "$T/in/lemon.png" "$T/mixed/"; echo "not a png" >"$T/mixed/broken.png"
run 1 "$APPEAR" compress "$T/mixed" --class "$T/fruit.cmf" --out-dir "$T/mixed-out"
stderr_has "broken.png"; stdout_has "1 of 2 images done, 1 failed"
[[ -s "$T/mixed-out/lemon.apc" && ! -e "$T/mixed-out/broken.apc" ]] || fail "batch outputs: $(ls "$T/mixed-out")"
no_temporaries "$T/mixed-out"
pass "compress never overwrites an input and continues past a bad file"

# The defaults are a codec: on a real photograph (opencv's orange, 512x512, no alpha) the .apc is
# smaller than the PNG of the same pixels and the report's bits per pixel are the file's.
orange=$(need_sample orange.jpg)
oiiotool "$orange" --resize 512x512 -d uint8 -o "$T/orange.png"
"$APPEAR" compress "$T/orange.png" --class "$T/fruit.cmf" -o "$T/orange.apc" --json >"$T/o.json" 2>/dev/null ||
  fail "compress the orange at the defaults"
png=$(stat -c %s "$T/orange.png") apc=$(stat -c %s "$T/orange.apc")
((apc * 3 < png * 2)) || fail "the default .apc ($apc bytes) is not under two thirds of the PNG ($png bytes)"
bpp=$(json_get "$T/o.json" "['images'][0]['file_bits_per_pixel']")
/usr/bin/python3 -c "import sys; sys.exit(0 if abs($bpp - $apc * 8 / (512 * 512)) < 1e-6 else 1)" ||
  fail "reported $bpp bits per pixel for a file of $apc bytes"
pass "the default .apc of a 512x512 photograph is $apc bytes against the PNG's $png ($bpp bits per pixel)"
