# appear manifold with bad input: a message naming the input and the problem, exit 1, nothing
# written, inputs untouched. Usage errors exit 2.
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
cp "$lemon" "$T/lemon.png"
before=$(sha256sum "$T/lemon.png" | cut -d' ' -f1)
out="$T/out.d" && mkdir "$out"
check_clean() {
  no_temporaries "$out"
  [[ -z "$(ls -A "$out")" ]] || fail "partial output left: $(ls -A "$out")"
  [[ $(sha256sum "$T/lemon.png" | cut -d' ' -f1) == "$before" ]] || fail "input was modified"
}
"$APPEAR" manifold build "$T/lemon.png" --class lemon --keep 1 -o "$T/good.cmf" >/dev/null
"$APPEAR" manifold histogram "$T/lemon.png" -o "$T/good.cmh" >/dev/null

# Readers of every kind.
run 1 "$APPEAR" manifold build "$T/missing.png" --class x -o "$out/m.cmf"; stderr_has "$T/missing.png: no such file"; check_clean
mkdir "$T/empty"; run 1 "$APPEAR" manifold build "$T/empty" --class x -o "$out/m.cmf"; stderr_has "holds no image files"; check_clean
: >"$T/none.txt"; run 1 "$APPEAR" manifold build "$T/none.txt" --class x -o "$out/m.cmf"; stderr_has "names no inputs"; check_clean
echo "not a png" >"$T/text.png"; run 1 "$APPEAR" manifold build "$T/text.png" --class x -o "$out/m.cmf"; stderr_has "$T/text.png"; check_clean
# A 1x1 image: the background mask removes its only pixel; the message names it and the way out.
oiiotool --pattern constant:color=0.8,0.6,0.2 1x1 3 -d uint8 -o "$T/one.png"
run 1 "$APPEAR" manifold build "$T/one.png" --class x -o "$out/m.cmf"
stderr_has "no colours to learn from: $T/one.png (mask background kept 0 of 1 pixel)"
stderr_has "try --mask none"; check_clean
run 0 "$APPEAR" manifold histogram "$T/one.png" -o "$T/one.cmh"
stderr_has "warning: no colours to learn from"; stdout_has "1 input, 0 samples"
head -c 100 "$T/good.cmf" >"$T/cut.cmf"
run 1 "$APPEAR" manifold inspect "$T/cut.cmf"; stderr_has "$T/cut.cmf: truncated"
run 1 "$APPEAR" manifold palette "$T/cut.cmf" -o "$out/p.gpl"; stderr_has "$T/cut.cmf"; check_clean
cp "$T/good.cmf" "$T/flip.cmf"; printf '\x00' | dd of="$T/flip.cmf" bs=1 seek=40 conv=notrunc status=none
run 1 "$APPEAR" manifold inspect "$T/flip.cmf"; stderr_has "$T/flip.cmf"
run 1 "$APPEAR" manifold inspect "$T/lemon.png"; stderr_has "bad signature"
echo '{"format":"appear-histogram","version":1}' >"$T/bad.cmh"
run 1 "$APPEAR" manifold build "$T/bad.cmh" --class x -o "$out/m.cmf"; stderr_has "$T/bad.cmh"; check_clean
run 1 "$APPEAR" manifold merge "$T/good.cmh" "$T/bad.cmh" -o "$out/m.cmh"; stderr_has "$T/bad.cmh"; check_clean
"$APPEAR" manifold histogram "$T/lemon.png" --bins 8 -o "$T/other.cmh" >/dev/null
run 1 "$APPEAR" manifold merge "$T/good.cmh" "$T/other.cmh" -o "$out/m.cmh"; stderr_has "different settings"; check_clean
printf 'L,a,b\n50,x,3\n' >"$T/bad.csv"; run 1 "$APPEAR" manifold build "$T/bad.csv" --class x -o "$out/m.cmf"; stderr_has "$T/bad.csv:2"; check_clean
printf 'name,value\n' >"$T/nohdr.csv"; run 1 "$APPEAR" manifold build "$T/nohdr.csv" --class x -o "$out/m.cmf"; stderr_has "header"; check_clean
echo "junk" >"$T/junk.mat"; run 1 "$APPEAR" manifold build "$T/junk.mat" --class x -o "$out/m.cmf"; stderr_has "$T/junk.mat"; check_clean
run 2 "$APPEAR" manifold family --class x --member "$T/lemon.png" -o "$out/f.json"; stderr_has "expected T:INPUT"; check_clean
run 1 "$APPEAR" manifold family --class x --member "0:$T/lemon.png" --member "1:$T/missing.png" -o "$out/f.json"; stderr_has "$T/missing.png"; check_clean
run 1 "$APPEAR" manifold family --class x --member "0:$T/lemon.png" -o "$out/f.txt"; stderr_has "must end in .json"; check_clean
echo '{}' >"$T/fam.json"; run 1 "$APPEAR" manifold family-at "$T/fam.json" --at 0 -o "$out/m.cmf"; stderr_has "$T/fam.json"; check_clean
if vrhel=$(find "${APPEAR_SAMPLES:-/nonexistent}" -name sur_vrhel.mat 2>/dev/null | head -1) && [[ -n "$vrhel" ]]; then
  run 1 "$APPEAR" manifold build "$vrhel" --label '^nothing-like-this' --class x -o "$out/m.cmf"; stderr_has "no spectrum's label matches"; check_clean
  run 1 "$APPEAR" manifold build "$vrhel" --label '(' --class x -o "$out/m.cmf"; stderr_has "not a regular expression"; check_clean
fi
# An image with alpha = 0 everywhere: nothing to learn from.
oiiotool "$T/lemon.png" --ch R,G,B,A=0.0 -o "$T/clear.png"
run 1 "$APPEAR" manifold build "$T/clear.png" --class x -o "$out/m.cmf"; stderr_has "empty"; check_clean

# Outputs.
run 1 "$APPEAR" manifold build "$T/lemon.png" --class x -o "$out/m.png"; stderr_has "must end in .cmf"; check_clean
run 1 "$APPEAR" manifold histogram "$T/lemon.png" -o "$T/lemon.png"; stderr_has "must end in .cmh"
: >"$T/plainfile"  # a folder that cannot be made: under a regular file
run 1 "$APPEAR" manifold build "$T/good.cmh" --class x -o "$T/plainfile/d/m.cmf"
stderr_has "-o $T/plainfile/d/m.cmf: cannot create the folder"; check_clean
run 2 "$APPEAR" manifold histogram "$T/lemon.png" --shard 3/3 -o "$out/m.cmh"; stderr_has "0 <= i < N"; check_clean
run 2 "$APPEAR" manifold histogram "$T/lemon.png" --shard x -o "$out/m.cmh"; stderr_has "expected i/N"; check_clean
run 1 "$APPEAR" manifold palette "$T/good.cmf" -o "$out/p.xyz"; stderr_has "GIMP palette"; check_clean
run 1 "$APPEAR" manifold build "$T/good.cmh" --class x --dim 2 --min-radius 20 -o "$out/m.cmf"; stderr_has "r0"; check_clean

# Usage errors.
run 2 "$APPEAR" manifold build "$T/lemon.png" -o "$out/m.cmf"; stderr_has "--class"
run 2 "$APPEAR" manifold build "$T/lemon.png" --class x --dim 3 -o "$out/m.cmf"
run 2 "$APPEAR" manifold palette "$T/good.cmf" -n 0 -o "$out/p.gpl"
check_clean
pass "manifold bad input"
