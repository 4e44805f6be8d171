# appear subspace build / inspect on a real class (the samples' fish): the class aligns, the
# subspace is written and read back, its pictures are real images; bad input is refused with
# the input named, and nothing is written.
source "$(dirname "$0")/lib.sh"
clown=$(need_sample clownfish.png)
fish=$(dirname "$clown")
count=$(ls "$fish"/*.png | wc -l)
before=$(sha256sum "$fish"/*.png)

"$APPEAR" subspace build "$fish" --size 64 -o "$T/fish.subspace" --sheet "$T/sheet.png" --json >"$T/b.json" 2>"$T/b.err" \
  || fail "build: $(cat "$T/b.err")"
[[ $(json_get "$T/b.json" "['output']") == "$T/fish.subspace" ]] || fail "build report: $(cat "$T/b.json")"
kept=$(json_get "$T/b.json" "['kept']")
m=$(json_get "$T/b.json" "['basis_vectors']")
(( kept >= 2 && kept <= count )) || fail "kept $kept of $count"
(( m == kept - 1 )) || fail "$kept images should give $((kept - 1)) basis vectors, got $m"
# With every direction of a small class kept, the subspace explains all of its variance.
/usr/bin/python3 -c "import sys; sys.exit(0 if abs($(json_get "$T/b.json" "['variance_explained']['m30']['total']") - 1) < 1e-6 else 1)" \
  || fail "variance: $(cat "$T/b.json")"
iinfo "$T/sheet.png" | grep -q "4 channel" || fail "sheet: $(iinfo "$T/sheet.png")"
pass "build: $kept of $count fish aligned into $m basis vectors, sheet written"

"$APPEAR" subspace inspect "$T/fish.subspace" --out-dir "$T/inspect" --json >"$T/i.json" 2>/dev/null || fail "inspect"
[[ $(json_get "$T/i.json" "['basis_vectors']") == "$m" ]] || fail "inspect read another subspace: $(cat "$T/i.json")"
[[ $(json_get "$T/i.json" "['resolution']") == 32 ]] || fail "resolution"
iinfo "$T/inspect/mean.png" | grep -qE "64 x +64" || fail "mean picture: $(iinfo "$T/inspect/mean.png")"
iinfo "$T/inspect/basis.png" | grep -q "4 channel" || fail "basis picture"
"$APPEAR" subspace inspect "$T/fish.subspace" >"$T/i.txt" 2>&1 || fail "inspect (text)"
grep -q "deformation" "$T/i.txt" || fail "inspect table: $(cat "$T/i.txt")"
[[ $(sha256sum "$fish"/*.png) == "$before" ]] || fail "an input was modified"
pass "inspect: the variance table and pictures of the mean and directions"

# Edits: strokes recolour the query, a move changes its shape; the output has the query's size.
striped="$fish/stripedfish.png"
size=$(iinfo "$striped" | sed 's/.*: *\([0-9]*\) x *\([0-9]*\).*/\1x\2/')
oiiotool --create "$size" 4 --box:color=1,0.1,0,1:fill=1 40,35,80,60 -d uint8 -o "$T/strokes.png"
"$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --strokes "$T/strokes.png" --guidance "$T/guide.png" -o "$T/red.png" --json \
  >"$T/e.json" 2>"$T/e.err" || fail "edit: $(cat "$T/e.err")"
iinfo "$T/red.png" | grep -q "$(echo "$size" | sed 's/x/ x */')" || fail "the edit is not the query's size: $(iinfo "$T/red.png")"
"$APPEAR" diff "$striped" "$T/red.png" --json >"$T/d.json" 2>/dev/null || true
/usr/bin/python3 -c "import sys; sys.exit(0 if $(json_get "$T/d.json" "['delta_e00']['mean']") > 3 else 1)" || fail "the strokes changed nothing: $(cat "$T/d.json")"
"$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --move 120,50:120,20 --shape-only -o "$T/moved.png" >/dev/null 2>&1 || fail "move"
"$APPEAR" diff "$striped" "$T/moved.png" --json >"$T/m.json" 2>/dev/null || true
/usr/bin/python3 -c "import sys; sys.exit(0 if $(json_get "$T/m.json" "['delta_e00']['mean']") > 0.5 else 1)" || fail "the move changed nothing"
pass "edit: strokes recolour (mean dE00 $(json_get "$T/d.json" "['delta_e00']['mean']")), a move reshapes"

mkdir "$T/ideas"
"$APPEAR" subspace suggest "$striped" "$clown" --subspace "$T/fish.subspace" --out-dir "$T/ideas" --json >"$T/s.json" 2>/dev/null || fail "suggest"
n=$(json_get "$T/s.json" "['images'][0]['suggestions']")
(( n >= 2 )) || fail "suggestions: $(cat "$T/s.json")"
[[ -s "$T/ideas/stripedfish.png" && -s "$T/ideas/clownfish.png" ]] || fail "no galleries"
pass "suggest: $n suggestions per query, a gallery each"

mkdir "$T/bad"
run 1 "$APPEAR" subspace build "$fish" --size 64 -o "$T/bad/x.cmf"; stderr_has "must end in .subspace"
run 1 "$APPEAR" subspace build "$T/missing" -o "$T/bad/x.subspace"; stderr_has "$T/missing"
echo "not an image" >"$T/bad/broken.png"
run 1 "$APPEAR" subspace build "$clown" "$T/bad/broken.png" --size 64 -o "$T/bad/x.subspace"; stderr_has "$T/bad/broken.png"
run 1 "$APPEAR" subspace build "$clown" "$clown" --size 64 --resolution 1 -o "$T/bad/x.subspace"; stderr_has "resolution"
run 2 "$APPEAR" subspace build "$clown" --size 10 -o "$T/bad/x.subspace"
[[ -z $(ls "$T/bad" | grep -v broken.png) ]] || fail "a failed build left files: $(ls "$T/bad")"
cp "$clown" "$T/bad/copy.png"
run 1 "$APPEAR" subspace build "$T/bad/copy.png" -o "$T/bad/copy.png"
head -c 300 "$T/fish.subspace" >"$T/bad/cut.subspace"
run 1 "$APPEAR" subspace inspect "$T/bad/cut.subspace"; stderr_has "$T/bad/cut.subspace"; stderr_has "truncated"
cp "$clown" "$T/bad/png.subspace"
run 1 "$APPEAR" subspace inspect "$T/bad/png.subspace"; stderr_has "bad signature"
run 1 "$APPEAR" subspace inspect "$T/bad/none.subspace"; stderr_has "$T/bad/none.subspace"
run 1 "$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --move 1,2:3 -o "$T/bad/e.png"; stderr_has "--move '1,2:3'"
run 1 "$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --strokes "$clown" -o "$T/bad/e.png"; stderr_has "$clown"
run 1 "$APPEAR" subspace edit "$striped" --subspace "$T/bad/cut.subspace" -o "$T/bad/e.png"; stderr_has "truncated"
mkdir "$T/ideas2"
run 1 "$APPEAR" subspace suggest "$striped" "$T/bad/broken.png" --subspace "$T/fish.subspace" --out-dir "$T/ideas2"; stdout_has "1 failed"
stderr_has "$T/bad/broken.png"
[[ -s "$T/ideas2/stripedfish.png" && ! -e "$T/ideas2/broken.png" ]] || fail "suggest did not go past the bad file: $(ls "$T/ideas2")"
[[ ! -e "$T/bad/e.png" ]] || fail "a failed edit wrote its output"
cmp -s "$clown" "$T/bad/copy.png" || fail "the input named as output was overwritten"
no_temporaries "$T"
pass "bad input: named, exit 1 (usage 2), nothing written"
