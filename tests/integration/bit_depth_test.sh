# Bit depth is kept (issue 15, point 3): every verb that writes an image back writes it in the
# input's storage where the format stores it (16-bit PNG stays 16-bit, float EXR stays float),
# as oiiotool does; --type overrides, and a type the format cannot store falls back sensibly
# (float into PNG: 16-bit; anything into JPEG: 8-bit).
source "$(dirname "$0")/lib.sh"
apple=$(need_sample apple.jpg)
oiiotool "$apple" --resize 64x48 -d uint16 -o "$T/a16.png"
oiiotool "$apple" --resize 64x48 -d uint16 -o "$T/a16.tif"
oiiotool "$apple" --resize 64x48 -d uint8 -o "$T/a8.tif"
oiiotool "$apple" --resize 64x48 --colorconvert sRGB linear -d float -o "$T/af.exr"
oiiotool "$apple" --resize 64x48 --colorconvert sRGB linear -d half -o "$T/ah.exr"
"$APPEAR" manifold build "$T/a16.png" --class fruit --dim 1 --mask none -o "$T/f.cmf" \
  >/dev/null 2>&1 || fail "manifold build failed"

# stored FILE: the per-channel storage iinfo reports (uint8, uint16, half, float).
stored() { iinfo "$1" | sed -E 's/.*channel, ([a-z0-9]+) .*/\1/'; }
expect_type() { [[ "$(stored "$1")" == "$2" ]] || fail "$3: $1 is $(stored "$1"), expected $2"; }

for f in a16.png a16.tif a8.tif af.exr ah.exr; do
  want=$(stored "$T/$f")
  run 0 "$APPEAR" wb "$T/$f" --method grey-world -o "$T/wb-$f"
  expect_type "$T/wb-$f" "$want" "wb"
  run 0 "$APPEAR" ocio apply "$T/f.cmf" "$T/$f" --strength 0.5 -o "$T/ocio-$f"
  expect_type "$T/ocio-$f" "$want" "ocio apply"
  run 0 "$APPEAR" ocio apply "$T/f.cmf" "$T/$f" --strength 0.5 --quality table -o "$T/table-$f"
  expect_type "$T/table-$f" "$want" "ocio apply --quality table"
  run 0 "$APPEAR" stylize "$T/$f" --class "$T/f.cmf" -o "$T/sty-$f"
  expect_type "$T/sty-$f" "$want" "stylize"
  run 0 "$APPEAR" compress "$T/$f" --class "$T/f.cmf" -o "$T/c-$f.apc"
  run 0 "$APPEAR" decompress "$T/c-$f.apc" -o "$T/d-$f"
  expect_type "$T/d-$f" "$want" "compress + decompress"
done
pass "wb, ocio apply, stylize and decompress keep uint16 PNG/TIFF, uint8 TIFF, half and float EXR"

# --type overrides the input's storage.
run 0 "$APPEAR" wb "$T/a16.png" --method grey-world --type uint8 -o "$T/t8.png"
expect_type "$T/t8.png" uint8 "wb --type uint8"
run 0 "$APPEAR" ocio apply "$T/f.cmf" "$T/af.exr" --type half -o "$T/th.exr"
expect_type "$T/th.exr" half "ocio apply --type half"
run 0 "$APPEAR" decompress "$T/c-a16.png.apc" --type uint8 -o "$T/td.png"
expect_type "$T/td.png" uint8 "decompress --type uint8"
pass "--type overrides"

# Into a format that cannot store the input's type: float into PNG is 16-bit, into JPEG 8-bit;
# an 8-bit input into EXR is EXR's half.
run 0 "$APPEAR" wb "$T/af.exr" --method grey-world -o "$T/f2.png"
expect_type "$T/f2.png" uint16 "float EXR -> PNG"
run 0 "$APPEAR" wb "$T/a16.png" --method grey-world -o "$T/f2.jpg"
expect_type "$T/f2.jpg" uint8 "uint16 PNG -> JPEG"
oiiotool "$apple" --resize 64x48 -o "$T/a8.png"
run 0 "$APPEAR" wb "$T/a8.png" --method grey-world -o "$T/f2.exr"
expect_type "$T/f2.exr" half "uint8 PNG -> EXR"
pass "formats that cannot store the input's type fall back as documented"
