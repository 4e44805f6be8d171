# The batch verbs' outputs (issue 15, points 1 and 2): inputs that would write one file are
# refused before any work (exit 2, naming both), --keep-folders keeps same-named inputs from
# different folders apart, the shards of an array job are checked against the whole list,
# output folders are made (parents too) and proven writable before the first image is read.
source "$(dirname "$0")/lib.sh"
apple=$(need_sample apple.jpg)
mkdir -p "$T/c1" "$T/c2" "$T/odd"
oiiotool "$apple" --resize 64x48 -o "$T/c1/x.png"
oiiotool "$apple" --resize 64x48 --mulc 0.8,1,1 -o "$T/c2/x.png"
oiiotool "$apple" --resize 16x12 -d uint16 -o "$T/odd/orange16.png"
oiiotool "$apple" --resize 16x12 -d uint16 -o "$T/odd/orange16.tif"

# Two inputs of one name from two folders: refused, both named, nothing written.
run 2 "$APPEAR" wb "$T/c1/x.png" "$T/c2/x.png" --method grey-world --out-dir "$T/res"
stderr_has "$T/c1/x.png and $T/c2/x.png would both be written to $T/res/x.png"
stderr_has "--keep-folders"
[[ ! -e "$T/res/x.png" ]] || fail "an output was written before the collision was refused"

# --keep-folders mirrors the inputs' folders below their common one.
run 0 "$APPEAR" wb "$T/c1/x.png" "$T/c2/x.png" --method grey-world --out-dir "$T/res" \
  --keep-folders
[[ -f "$T/res/c1/x.png" && -f "$T/res/c2/x.png" ]] || fail "--keep-folders: $(find "$T/res")"
stdout_has "2 of 2 images done"

# One stem, two extensions, one output extension: refused (keeping folders cannot help).
"$APPEAR" manifold build "$T/c1/x.png" "$T/c2/x.png" --class fruit --dim 1 --mask none \
  -o "$T/f.cmf" >/dev/null 2>&1 || fail "manifold build failed"
run 2 "$APPEAR" compress "$T/odd" --class "$T/f.cmf" --out-dir "$T/apc"
stderr_has "orange16.png and $T/odd/orange16.tif would both be written to $T/apc/orange16.apc"
stderr_has "give them different names"
[[ -z "$(ls -A "$T/apc" 2>/dev/null)" ]] || fail "compress wrote before refusing: $(ls "$T/apc")"

# A shard is checked against the whole list: shard 1/2 holds only c2/x.png but collides with
# what shard 0/2 writes into the same folder.
run 2 "$APPEAR" wb "$T/c1/x.png" "$T/c2/x.png" --method grey-world --out-dir "$T/sh" --shard 1/2
stderr_has "would both be written to $T/sh/x.png"

# Usage errors exit 2: no -o/--out-dir, a shard outside its array, -o with several inputs.
run 2 "$APPEAR" wb "$T/c1/x.png" --method grey-world
stderr_has "give either -o FILE"
run 2 "$APPEAR" wb "$T/c1/x.png" --method grey-world --out-dir "$T/o5" --shard 5/4
stderr_has "--shard '5/4'"
run 2 "$APPEAR" wb "$T/c1/x.png" "$T/c2/x.png" --method grey-world -o "$T/one.png"
stderr_has "-o takes one input (2 given)"

# Output folders are made, parents too, for --out-dir and for -o.
run 0 "$APPEAR" wb "$T/c1/x.png" --method grey-world --out-dir "$T/new/deeper/still"
[[ -f "$T/new/deeper/still/x.png" ]] || fail "--out-dir was not created"
run 0 "$APPEAR" wb "$T/c1/x.png" --method grey-world -o "$T/made/for/me.png"
[[ -f "$T/made/for/me.png" ]] || fail "-o's folder was not created"

# An output under a regular file cannot be made (root ignores permissions, so this is the test):
# refused before any image is read, naming the option, exit 1.
: >"$T/plain"
run 1 "$APPEAR" wb "$T/c1/x.png" --method grey-world --out-dir "$T/plain/sub"
stderr_has "--out-dir $T/plain/sub: cannot create the folder"
run 1 "$APPEAR" wb "$T/c1/x.png" --method grey-world -o "$T/plain/sub/x.png"
stderr_has "-o $T/plain/sub/x.png: cannot create the folder"
# Every verb that writes: an output under a regular file is refused before any reading or work
# (a subspace build used to run its whole alignment first), naming the option; exit 1.
bad="$T/plain/sub"
verbs=(
  "-o|manifold histogram $T/c1 --mask none -o $bad/h.cmh"
  "-o|manifold build $T/c1 --class x --mask none -o $bad/m.cmf"
  "--masks-out|manifold build $T/c1 --class x --mask none -o $T/m.cmf --masks-out $bad"
  "-o|manifold merge $T/none.cmh -o $bad/h.cmh"
  "-o|manifold palette $T/f.cmf -o $bad/p.gpl"
  "--strip|manifold inspect $T/f.cmf --strip $bad/s.png"
  "-o|subspace build $T/c1/x.png $T/c2/x.png -o $bad/s.subspace"
  "--sheet|subspace build $T/c1/x.png $T/c2/x.png -o $T/s.subspace --sheet $bad/sheet.png"
  "-o|diff $T/c1/x.png $T/c2/x.png -o $bad/d.exr"
  "--out-dir|ocio bake $T/f.cmf --out-dir $bad"
  "--out-dir|compress $T/c1/x.png --class $T/f.cmf --out-dir $bad"
  "--out-dir|suggest $T/c1/x.png --class $T/f.cmf --out-dir $bad"
)
for v in "${verbs[@]}"; do
  option=${v%%|*} args=${v#*|}
  # shellcheck disable=SC2086  # the arguments are words on purpose
  run 1 "$APPEAR" $args
  stderr_has "$option "
  grep -qE "cannot create the folder|is not a folder" "$T/err" || fail "$args: $(cat "$T/err")"
done
[[ ! -e "$T/s.subspace" && ! -e "$T/m.cmf" ]] || fail "a verb wrote its output before refusing"
no_temporaries "$T"
pass "collisions refused (also across shards), --keep-folders, usage errors exit 2, folders made"
