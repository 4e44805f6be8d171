# Bad input to appear compress / decompress, reader by reader and option by option: a message
# naming the input and the problem, exit 1 (2 for a usage error), nothing written, inputs untouched.
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
"$APPEAR" manifold build "$lemon" --class lemon --dim 1 -o "$T/lemon.cmf" >/dev/null 2>&1
"$APPEAR" compress "$lemon" --class "$T/lemon.cmf" -o "$T/good.apc" >/dev/null 2>&1 || fail "compress"
mkdir "$T/dest"
empty_out() { [[ -z "$(ls -A "$T/dest")" ]] || fail "partial output: $(ls -A "$T/dest")"; }

# The .apc reader: every damage is named.
python3 - "$T" <<'PY'
import sys, struct
t = sys.argv[1]
b = bytearray(open(f"{t}/good.apc", "rb").read())
open(f"{t}/truncated.apc", "wb").write(b[: len(b) // 2])
bad = bytearray(b); bad[1] = ord("X"); open(f"{t}/magic.apc", "wb").write(bad)
fut = bytearray(b); fut[8] = 9; open(f"{t}/future.apc", "wb").write(fut)
flip = bytearray(b); flip[len(b) // 2] ^= 0xFF; open(f"{t}/damaged.apc", "wb").write(flip)
extra = bytearray(b) + b"xx"; open(f"{t}/trailing.apc", "wb").write(extra)
PY
printf '' >"$T/empty.apc"
for case in "truncated:truncated" "magic:not an .apc file" "future:format version 9" "damaged:checksum mismatch" \
            "trailing:unexpected bytes" "empty:not an .apc file"; do
  name=${case%%:*}; msg=${case#*:}
  run 1 "$APPEAR" decompress "$T/$name.apc" -o "$T/dest/x.png"; stderr_has "$T/$name.apc"; stderr_has "$msg"
done
run 1 "$APPEAR" decompress "$T/missing.apc" -o "$T/dest/x.png"; stderr_has "$T/missing.apc"
run 2 "$APPEAR" decompress "$T/good.apc" -o "$T/dest/x.png" --ext .nosuchformat; stderr_has "nosuchformat"
: >"$T/plainfile"  # a folder that cannot be made: its parent is a regular file
run 1 "$APPEAR" decompress "$T/good.apc" -o "$T/plainfile/x.png"; stderr_has "plainfile exists and is not a folder"
empty_out
pass "decompress names every damaged .apc and writes nothing"

# compress: bad bits, a bad manifold, a bad image, missing folders.
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --t-bits 0 -o "$T/dest/a.apc"; stderr_has "t1 needs at least one bit"
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --t-bits 17 -o "$T/dest/a.apc"; stderr_has "[0, 16]"
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --t2-bits 3 -o "$T/dest/a.apc"; stderr_has "a curve has no t2"
run 2 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --residual-bits 1,2,3 -o "$T/dest/a.apc"; stderr_has "one or two widths"
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --lightness-bits 20 -o "$T/dest/a.apc"; stderr_has "lightness"
cp "$T/good.apc" "$T/notcmf.cmf"
run 1 "$APPEAR" compress "$lemon" --class "$T/notcmf.cmf" -o "$T/dest/a.apc"; stderr_has "$T/notcmf.cmf"
run 2 "$APPEAR" compress "$lemon" -o "$T/dest/a.apc"
echo "junk" >"$T/junk.png"
run 1 "$APPEAR" compress "$T/junk.png" --class "$T/lemon.cmf" -o "$T/dest/a.apc"; stderr_has "$T/junk.png"
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --out-dir "$T/plainfile/d"; stderr_has "cannot create the folder"
run 2 "$APPEAR" compress "$lemon" "$lemon" --class "$T/lemon.cmf" -o "$T/dest/a.apc"; stderr_has "-o takes one input"
run 2 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --out-dir "$T/dest" --shard 2/2; stderr_has "--shard"
# --train: a missing path, a bad training image, a folder without images.
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --train "$T/no-such-dir" -o "$T/dest/a.apc"; stderr_has "$T/no-such-dir"
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --train "$lemon" "$T/junk.png" -o "$T/dest/a.apc"; stderr_has "$T/junk.png"
mkdir "$T/no-images"; echo "notes" >"$T/no-images/readme.txt.bak"
run 1 "$APPEAR" compress "$lemon" --class "$T/lemon.cmf" --train "$T/no-images" -o "$T/dest/a.apc"; stderr_has "$T/no-images"
empty_out
no_temporaries "$T/dest"
pass "compress refuses bad bits, manifolds, images, folders and training sets and writes nothing"
