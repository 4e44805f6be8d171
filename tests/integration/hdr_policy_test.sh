# One policy for HDR, negative and non-finite values across verbs (issue 15, point 4):
# `ocio apply --quality table` carries values beyond its table's range as the exact look does
# (it used to clip 1000 to 16 and -0.5 to 0); the baked files in stock OCIO clamp to [0, 16], as
# docs/ocio.md says; every verb refuses an image with NaN or Inf (naming the count, the batch going
# on), and no output holds one.
source "$(dirname "$0")/lib.sh"
apple=$(need_sample apple.jpg)
oiiotool "$apple" --resize 48x36 -o "$T/a.png"
"$APPEAR" manifold build "$T/a.png" --class fruit --dim 1 --mask none -o "$T/f.cmf" \
  >/dev/null 2>&1 || fail "manifold build failed"
oiiotool --pattern constant:color=1000,0.5,0.2 2x1 3 --pattern constant:color=-0.5,0.3,0.2 2x1 3 \
  --mosaic 2x1 --pattern constant:color=0.4,0.3,0.1 2x1 3 --mosaic 2x1 -d float -o "$T/hdr.exr"
# px FILE X CHANNEL: one value, as oiiotool prints it.
px() { oiiotool --dumpdata:empty=0 "$1" | sed -n "s/.*Pixel ($2, 0): //p" | cut -d' ' -f$(( $3 + 1 )); }
near() { python3 -c "import sys; sys.exit(0 if abs($1 - ($2)) <= $3 else 1)" || fail "$4: $1, expected $2"; }

for q in exact table; do
  run 0 "$APPEAR" ocio apply "$T/f.cmf" "$T/hdr.exr" --strength 0.7 --quality $q -o "$T/$q.exr"
  near "$(px "$T/$q.exr" 0 0)" 1000 1e-3 "$q: 1000 passes through"
  near "$(px "$T/$q.exr" 2 0)" -0.5 1e-4 "$q: -0.5 passes through"
done
# In range the table is the table (within its 65^3 error of the exact look).
near "$(px "$T/table.exr" 4 0)" "$(px "$T/exact.exr" 4 0)" 0.01 "in range, table against exact"
pass "the table carries HDR and negative values as the exact look does"

run 0 "$APPEAR" ocio bake "$T/f.cmf" --strength 0.7 --out-dir "$T/looks"
OCIO="$T/looks/config.ocio" ocioconvert "$T/hdr.exr" "Linear Rec.709" "$T/stock.exr" fruit_project \
  >/dev/null || fail "ocioconvert"
near "$(px "$T/stock.exr" 0 0)" 16 1e-3 "stock OCIO clamps 1000 to 2^stops"
near "$(px "$T/stock.exr" 2 0)" 0 1e-4 "stock OCIO clamps -0.5 to 0"
near "$(px "$T/stock.exr" 4 0)" "$(px "$T/table.exr" 4 0)" 2e-3 "in range, stock and table agree"
pass "the baked files clamp to [0, 16] in stock OCIO, as documented"

oiiotool --pattern constant:color=0,0.5,1 8x8 3 --powc -1 --mulc 0 -d float -o "$T/nan.exr"
oiiotool --pattern constant:color=0.4,0.3,0.2 8x8 3 -d float -o "$T/ok.exr"
mkdir "$T/batch" && cp "$T/nan.exr" "$T/ok.exr" "$T/batch/"
for verb in "wb --method grey-world" "ocio apply $T/f.cmf" "compress --class $T/f.cmf" \
  "stylize --class $T/f.cmf" "suggest --class $T/f.cmf"; do
  read -r -a words <<<"$verb"
  case ${words[0]} in ocio) cmd=("${words[@]:0:3}") rest=() ;; *) cmd=("${words[0]}") rest=("${words[@]:1}") ;; esac
  run 1 "$APPEAR" "${cmd[@]}" "$T/batch" "${rest[@]}" --out-dir "$T/o-${words[0]}"
  stderr_has "nan.exr: 64 pixel values are NaN or infinite"
  stdout_has "1 of 2 images done, 1 failed"
  [[ $(ls "$T/o-${words[0]}") == ok.* ]] || fail "$verb wrote $(ls "$T/o-${words[0]}")"
done
# The manifold verbs go on past a bad image too: the manifold is built from the others, the bad
# one is named, and the exit code says one was skipped.
cp "$T/a.png" "$T/batch/"
run 1 "$APPEAR" manifold build "$T/batch" --class fruit --dim 1 --mask none -o "$T/b.cmf" --json
stderr_has "nan.exr: 64 pixel values are NaN or infinite"
stderr_has "manifold build: 1 input of 3 skipped"
[[ -s "$T/b.cmf" ]] || fail "manifold build wrote nothing"
[[ $(json_get "$T/out" "['per_image'][1]['error']") == *"NaN or infinite"* ]] \
  || fail "per_image does not name the skipped input: $(cat "$T/out")"
run 1 "$APPEAR" diff "$T/nan.exr" "$T/ok.exr"
stderr_has "NaN or infinite"
pass "every verb refuses NaN and Inf with the count, and a batch goes on"
