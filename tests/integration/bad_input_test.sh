# Bad input: one clear message naming the file, exit 1, no partial output, inputs untouched.
source "$(dirname "$0")/lib.sh"
apple=$(need_sample apple.jpg)
cp "$apple" "$T/a.jpg"
before=$(sha256sum "$T/a.jpg" | cut -d' ' -f1)
out="$T/out.d" && mkdir "$out"

check_clean() {
  no_temporaries "$out"
  [[ -z "$(ls -A "$out")" ]] || fail "partial output left: $(ls -A "$out")"
  [[ $(sha256sum "$T/a.jpg" | cut -d' ' -f1) == "$before" ]] || fail "input was modified"
}

run 1 "$APPEAR" diff "$T/missing.png" "$T/a.jpg" -o "$out/m.exr"
stderr_has "$T/missing.png: no such file"; check_clean

run 1 "$APPEAR" diff "$T" "$T/a.jpg" -o "$out/m.exr"
stderr_has "is a folder"; check_clean

head -c 2000 "$T/a.jpg" >"$T/truncated.jpg"
run 1 "$APPEAR" diff "$T/truncated.jpg" "$T/a.jpg" -o "$out/m.exr"
stderr_has "$T/truncated.jpg"; check_clean

oiiotool "$T/a.jpg" -o "$T/a.png"
head -c 3000 "$T/a.png" >"$T/truncated.png"
run 1 "$APPEAR" diff "$T/truncated.png" "$T/a.png" -o "$out/m.exr"
stderr_has "$T/truncated.png"; check_clean

echo "not an image" >"$T/text.png"
run 1 "$APPEAR" diff "$T/text.png" "$T/a.jpg" -o "$out/m.exr"
stderr_has "$T/text.png"; check_clean

: >"$T/empty.exr"
run 1 "$APPEAR" diff "$T/empty.exr" "$T/a.jpg" -o "$out/m.exr"
stderr_has "$T/empty.exr"; check_clean

echo "P3 0 0 255" >"$T/zero.ppm"
run 1 "$APPEAR" diff "$T/zero.ppm" "$T/a.jpg"
stderr_has "$T/zero.ppm"; check_clean

printf 'data' >"$T/unknown.xyz123"
run 1 "$APPEAR" diff "$T/unknown.xyz123" "$T/a.jpg"
stderr_has "$T/unknown.xyz123"; check_clean
pass "missing, folder, truncated, non-image, empty, zero-size and unknown-format inputs"

# A header that claims 99999x99999 (30 GB as 8-bit RGB, 120 GB as float) is refused by name
# and size before anything is allocated, not reported as std::bad_alloc.
printf 'P6\n99999 99999\n255\n\x01\x02\x03' >"$T/huge.ppm"
run 1 "$APPEAR" diff "$T/huge.ppm" "$T/a.jpg" -o "$out/m.exr"
stderr_has "$T/huge.ppm: the header claims 99999x99999 pixels"; check_clean
grep -q "bad_alloc" "$T/err" && fail "an allocation failure reached the user: $(cat "$T/err")"
mkdir "$T/batch" && cp "$T/huge.ppm" "$T/batch/"
run 1 "$APPEAR" wb "$T/batch" --method grey-world --out-dir "$out"
stderr_has "$T/batch/huge.ppm: the header claims 99999x99999"; check_clean
pass "an image header claiming 99999x99999 pixels"

# The input is named once in a batch verb's message ("x.png: x.png: ..." before).
run 1 "$APPEAR" wb "$T/text.png" --method grey-world --out-dir "$out"
stderr_has "$T/text.png: cannot read as an image"
grep -qF "$T/text.png: $T/text.png" "$T/err" && fail "the input is named twice: $(cat "$T/err")"
check_clean
pass "messages name the input once"

# A subspace of one image spans nothing: refused before any alignment.
run 1 "$APPEAR" subspace build "$T/a.jpg" -o "$out/one.subspace"
stderr_has "a subspace needs at least 2 images of the class, got 1"; check_clean
pass "subspace build refuses a single image"

oiiotool --pattern constant:color=0,0.5,1 8x8 3 --powc -1 --mulc 0 -d float -o "$T/nan.exr"
oiiotool --pattern constant:color=0,0.5,1 8x8 3 -d float -o "$T/ok.exr"
run 1 "$APPEAR" diff "$T/nan.exr" "$T/ok.exr" -o "$out/m.exr"
stderr_has "$T/nan.exr: 64 pixel values are NaN or infinite"; check_clean
pass "NaN/Inf pixels"

# A folder that cannot be made (under a regular file; a missing one is made, parents too).
: >"$T/plainfile"
run 1 "$APPEAR" diff "$T/a.jpg" "$T/a.jpg" -o "$T/plainfile/such/m.exr"
stderr_has "-o $T/plainfile/such/m.exr: cannot create the folder"; check_clean
run 1 "$APPEAR" diff "$T/a.jpg" "$T/a.jpg" -o "$out/m.unknownext"
stderr_has "$out/m.unknownext"; check_clean
run 1 "$APPEAR" diff "$T/a.jpg" "$apple" -o "$T/a.jpg"
stderr_has "refusing to overwrite an input"; check_clean
pass "unwritable outputs and input protection"

# A full disk: a 64 KiB tmpfs, which a 512x512 float map cannot fit.
mkdir "$T/full"
if ! mount -t tmpfs -o size=64k tmpfs "$T/full" 2>/dev/null; then
  skip "cannot mount a tmpfs here (needs root) for the disk-full case; the other cases passed"
fi
baboon=$(need_sample baboon.jpg)
orange=$(need_sample orange.jpg)
for ext in exr png tif; do
  run 1 "$APPEAR" diff "$baboon" "$orange" -o "$T/full/map.$ext"
  stderr_has "$T/full/map.$ext: cannot write"
  # Files encoded in memory report the OS error; TIFF's own writer reports its failed scanline.
  [[ $ext == tif ]] || stderr_has "No space left on device"
  [[ -z "$(ls -A "$T/full")" ]] || fail "disk-full write left $(ls -A "$T/full")"
done
no_temporaries "$T/full"
pass "disk full: clear message, no partial file"
