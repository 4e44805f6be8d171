# appear subspace build / inspect / edit / suggest on a real class (the samples' fish): the class
# aligns, the subspace and its training set are written and read back, its pictures are real
# images; edits of a whole image, of an instance in a larger photograph (in place and as a clone)
# and of a batch; bad input is refused with the input named, and nothing is written.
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
# With every direction of a small class kept, the subspace explains all of its variance, reported
# at the rank it has (m=$m), not at ranks beyond it.
/usr/bin/python3 -c "import sys; sys.exit(0 if abs($(json_get "$T/b.json" "['variance_explained']['m$m']['total']") - 1) < 1e-6 else 1)" \
  || fail "variance: $(cat "$T/b.json")"
(( m >= 30 )) || [[ $(json_get "$T/b.json" ".get('variance_explained').get('m30') is None") == True ]] \
  || fail "variance reported at m=30 for $m vectors: $(cat "$T/b.json")"
iinfo "$T/sheet.png" | grep -q "4 channel" || fail "sheet: $(iinfo "$T/sheet.png")"
pass "build: $kept of $count fish aligned into $m basis vectors, sheet written"

"$APPEAR" subspace inspect "$T/fish.subspace" --out-dir "$T/inspect" --json >"$T/i.json" 2>/dev/null || fail "inspect"
[[ $(json_get "$T/i.json" "['basis_vectors']") == "$m" ]] || fail "inspect read another subspace: $(cat "$T/i.json")"
[[ $(json_get "$T/i.json" "['resolution']") == 32 ]] || fail "resolution"
iinfo "$T/inspect/mean.png" | grep -qE "64 x +64" || fail "mean picture: $(iinfo "$T/inspect/mean.png")"
iinfo "$T/inspect/basis.png" | grep -q "4 channel" || fail "basis picture"
"$APPEAR" subspace inspect "$T/fish.subspace" >"$T/i.txt" 2>&1 || fail "inspect (text)"
grep -q "deformation" "$T/i.txt" || fail "inspect table: $(cat "$T/i.txt")"
grep -q "alignment tree" "$T/i.txt" || fail "inspect tree: $(cat "$T/i.txt")"
[[ $(json_get "$T/i.json" "['training_set']") == True ]] || fail "the build kept no training set"
(( $(json_get "$T/i.json" "['alignment_tree'].__len__()") == count )) || fail "alignment tree: $(cat "$T/i.json")"
iinfo "$T/inspect/graph.png" | grep -q "4 channel" || fail "graph picture: $(iinfo "$T/inspect/graph.png")"
iinfo "$T/inspect/alignment.png" | grep -q "4 channel" || fail "alignment sheet"
[[ $(sha256sum "$fish"/*.png) == "$before" ]] || fail "an input was modified"
pass "inspect: the variance table, the alignment tree and pictures of the mean, directions, graph and alignments"

"$APPEAR" subspace build "$fish" --size 64 --without-images -o "$T/small.subspace" >/dev/null 2>&1 || fail "build --without-images"
(( $(stat -c %s "$T/small.subspace") < $(stat -c %s "$T/fish.subspace") )) || fail "--without-images is not smaller"
"$APPEAR" subspace inspect "$T/small.subspace" | grep -q "no training set" || fail "inspect of a subspace without images"
pass "build --without-images: a smaller file, no graph to show"

# Edits: strokes recolour the query, a move changes its shape; the output has the query's size.
striped="$fish/stripedfish.png"
size=$(iinfo "$striped" | sed 's/.*: *\([0-9]*\) x *\([0-9]*\).*/\1x\2/')
oiiotool --create "$size" 4 --box:color=1,0.1,0,1:fill=1 40,35,80,60 -d uint8 -o "$T/strokes.png"
"$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --strokes "$T/strokes.png" --guidance --baseline -o "$T/red.png" --json \
  >"$T/e.json" 2>"$T/e.err" || fail "edit: $(cat "$T/e.err")"
[[ -s "$T/red-guidance.png" && -s "$T/red-baseline.png" ]] || fail "--guidance / --baseline: $(ls "$T")"
(( $(json_get "$T/e.json" "['images'][0]['alignment_path'].__len__()") >= 1 )) || fail "no alignment path: $(cat "$T/e.json")"
iinfo "$T/red.png" | grep -q "$(echo "$size" | sed 's/x/ x */')" || fail "the edit is not the query's size: $(iinfo "$T/red.png")"
"$APPEAR" diff "$striped" "$T/red.png" --json >"$T/d.json" 2>/dev/null || true
/usr/bin/python3 -c "import sys; sys.exit(0 if $(json_get "$T/d.json" "['delta_e00']['mean']") > 3 else 1)" || fail "the strokes changed nothing: $(cat "$T/d.json")"
"$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --move 120,50:120,20 --shape-only -o "$T/moved.png" >/dev/null 2>&1 || fail "move"
"$APPEAR" diff "$striped" "$T/moved.png" --json >"$T/m.json" 2>/dev/null || true
/usr/bin/python3 -c "import sys; sys.exit(0 if $(json_get "$T/m.json" "['delta_e00']['mean']") > 0.5 else 1)" || fail "the move changed nothing"
pass "edit: strokes recolour (mean dE00 $(json_get "$T/d.json" "['delta_e00']['mean']")), a move reshapes"

# JSON stroke polylines recolour like the same stroke painted as an image.
cat >"$T/strokes.json" <<'JSON'
{"strokes": [{"colour": "#ff1a00", "width": 25, "points": [[45, 47], [75, 47]]}]}
JSON
"$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --strokes "$T/strokes.json" -o "$T/red-json.png" >/dev/null 2>&1 || fail "JSON strokes"
"$APPEAR" diff "$striped" "$T/red-json.png" --json >"$T/dj.json" 2>/dev/null || true
/usr/bin/python3 -c "import sys; sys.exit(0 if $(json_get "$T/dj.json" "['delta_e00']['mean']") > 3 else 1)" || fail "the JSON strokes changed nothing"
pass "edit: JSON stroke polylines recolour too"

# An instance in a larger photograph: the striped fish over a gradient at (60, 80), and its mask.
oiiotool "$striped" --originoffset +60+80 --pattern fill:top=0.3,0.6,0.8:bottom=0.1,0.25,0.4 400x250 4 --ch R,G,B,A=1 --over --ch R,G,B \
  -d uint8 -o "$T/reef.png"
oiiotool "$striped" --ch A --originoffset +60+80 --fullsize 400x250 --croptofull -d uint8 -o "$T/reef-mask.png"
cat >"$T/reef-strokes.json" <<'JSON'
{"strokes": [{"colour": "#ff1a00", "width": 25, "points": [[105, 127], [135, 127]]}]}
JSON
"$APPEAR" subspace edit "$T/reef.png" --mask "$T/reef-mask.png" --subspace "$T/fish.subspace" --strokes "$T/reef-strokes.json" \
  -o "$T/reef-red.png" --json >"$T/r.json" 2>"$T/r.err" || fail "masked edit: $(cat "$T/r.err")"
iinfo "$T/reef-red.png" | grep -qE "400 x +250, 3 channel" || fail "the masked edit is not the photo's size: $(iinfo "$T/reef-red.png")"
(( $(json_get "$T/r.json" "['images'][0]['instance']['x']") < 60 )) || fail "instance box: $(cat "$T/r.json")"
# Away from the instance the photo is untouched; on it, the colour changed.
crop() { oiiotool "$1" --cut "$2" -o "$3"; }
crop "$T/reef.png" 150x250+250+0 "$T/far-a.png"
crop "$T/reef-red.png" 150x250+250+0 "$T/far-b.png"
idiff -q "$T/far-a.png" "$T/far-b.png" >/dev/null || fail "the masked edit changed the photo away from the instance"
crop "$T/reef.png" 131x100+60+80 "$T/in-a.png"
crop "$T/reef-red.png" 131x100+60+80 "$T/in-b.png"
! idiff -q -fail 0.05 "$T/in-a.png" "$T/in-b.png" >/dev/null 2>&1 || fail "the masked edit changed nothing on the instance"
"$APPEAR" subspace edit "$T/reef.png" --mask "$T/reef-mask.png" --subspace "$T/fish.subspace" --clone 200,0 -o "$T/reef-two.png" \
  >/dev/null 2>&1 || fail "clone"
crop "$T/reef-two.png" 131x100+60+80 "$T/orig-b.png"
idiff -q "$T/in-a.png" "$T/orig-b.png" >/dev/null || fail "the clone changed the original instance"
crop "$T/reef.png" 131x100+260+80 "$T/clone-a.png"
crop "$T/reef-two.png" 131x100+260+80 "$T/clone-b.png"
! idiff -q -fail 0.05 "$T/clone-a.png" "$T/clone-b.png" >/dev/null 2>&1 || fail "no clone at +200,0"
pass "masked instance: edited in place (the rest untouched) and cloned beside the original"

# Aligned by hand: two point pairs instead of the automatic alignment.
"$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --correspond 20,50:40,120 --correspond 110,50:200,120 \
  --strokes "$T/strokes.json" -o "$T/by-hand.png" --json >"$T/h.json" 2>/dev/null || fail "--correspond"
(( $(json_get "$T/h.json" "['images'][0]['alignment_path'].__len__()") == 0 )) || fail "a manual alignment went through the graph"
[[ -s "$T/inspect/reference.png" ]] || fail "inspect wrote no reference.png for --correspond"
pass "edit: aligned by hand with --correspond"

# A batch: two queries, one move each, into --out-dir.
mkdir "$T/batch"
"$APPEAR" subspace edit "$striped" "$clown" --subspace "$T/fish.subspace" --move 10,40:10,30 --shape-only --out-dir "$T/batch" \
  >"$T/batch.out" 2>&1 || fail "batch edit: $(cat "$T/batch.out")"
[[ -s "$T/batch/stripedfish.png" && -s "$T/batch/clownfish.png" ]] || fail "batch outputs: $(ls "$T/batch")"
grep -q "2 of 2 images done, 0 failed" "$T/batch.out" || fail "batch summary: $(cat "$T/batch.out")"
pass "batch edit: two queries into --out-dir"

mkdir "$T/ideas"
"$APPEAR" subspace suggest "$striped" "$clown" --subspace "$T/fish.subspace" --out-dir "$T/ideas" --json >"$T/s.json" 2>/dev/null || fail "suggest"
n=$(json_get "$T/s.json" "['images'][0]['suggestions']")
(( n >= 2 )) || fail "suggestions: $(cat "$T/s.json")"
[[ -s "$T/ideas/stripedfish.png" && -s "$T/ideas/clownfish.png" ]] || fail "no galleries"
pass "suggest: $n suggestions per query, a gallery each"

# The edit-quality protocol on three real cut-outs: every member held out once, every method
# measured, the worst cases drawn, and colour edits leave the outside of the instance alone.
fruit=$(dirname "$(need_sample apple_red.png)")
"$APPEAR" subspace evaluate "$fruit/apple_red.png" "$fruit/apple_green.png" "$fruit/lemon.png" --size 64 \
  --out-dir "$T/quality" --json >"$T/q.json" 2>"$T/q.err" || fail "evaluate: $(cat "$T/q.err")"
[[ $(json_get "$T/q.json" "['members']") == 3 ]] || fail "evaluate members: $(cat "$T/q.json")"
(( $(json_get "$T/q.json" "['summary'].__len__()") == 10 )) || fail "evaluate rows: $(cat "$T/q.json")"
(( $(wc -l <"$T/quality/edit-quality.csv") == 1 + 3 * (3 * 4 + 2 * 3) )) || fail "records: $(wc -l <"$T/quality/edit-quality.csv")"
for k in colour shape warp; do iinfo "$T/quality/worst-$k.png" | grep -q "4 channel" || fail "worst-$k.png"; done
outside=$(/usr/bin/python3 -c "import json; d = json.load(open('$T/q.json')); print([r['outside_changed'] for r in d['summary'] if r['kind'] == 'colour'])")
[[ "$outside" == "[0, 0, 0, 0]" ]] || fail "a colour edit changed pixels outside the instance: $outside"
grep -q "subspace edit" "$T/quality/edit-summary.csv" || fail "summary: $(cat "$T/quality/edit-summary.csv")"
pass "evaluate: 3 members held out in turn, 10 methods-by-kind rows, worst cases drawn, outside untouched"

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
echo '{"strokes": [{"colour": "#ff0000", "width": -1, "points": [[1, 2]]}]}' >"$T/bad/s.json"
run 1 "$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --strokes "$T/bad/s.json" -o "$T/bad/e.png"; stderr_has "$T/bad/s.json: stroke 1"
run 1 "$APPEAR" subspace edit "$T/reef.png" --mask "$clown" --subspace "$T/fish.subspace" -o "$T/bad/e.png"; stderr_has "$clown"
oiiotool --create 400x250 1 -d uint8 -o "$T/black.png"
run 1 "$APPEAR" subspace edit "$T/reef.png" --mask "$T/black.png" --subspace "$T/fish.subspace" -o "$T/bad/e.png"; stderr_has "marks no pixel"
run 1 "$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --correspond 1,2:3 -o "$T/bad/e.png"; stderr_has "--correspond '1,2:3'"
run 1 "$APPEAR" subspace edit "$T/reef.png" --mask "$T/reef-mask.png" --clone 20 --subspace "$T/fish.subspace" -o "$T/bad/e.png"
stderr_has "--clone '20'"
run 1 "$APPEAR" subspace edit "$striped" --subspace "$T/fish.subspace" --guidance --strokes "$T/bad/none.json" -o "$T/bad/e.png"
stderr_has "$T/bad/none.json"
run 1 "$APPEAR" subspace evaluate "$clown" "$striped" --out-dir "$T/bad/q"; stderr_has "at least 3"
oiiotool "$clown" --ch R,G,B -o "$T/bad/opaque.png"
run 1 "$APPEAR" subspace evaluate "$clown" "$striped" "$T/bad/opaque.png" --out-dir "$T/bad/q"; stderr_has "$T/bad/opaque.png: no alpha"
run 1 "$APPEAR" subspace evaluate "$clown" "$striped" "$T/bad/broken.png" --out-dir "$T/bad/q"; stderr_has "$T/bad/broken.png"
run 1 "$APPEAR" subspace evaluate "$clown" "$striped" "$fruit/lemon.png" --out-dir "$T/bad/copy.png/q"; stderr_has "--out-dir"
[[ ! -e "$T/bad/q/edit-quality.csv" ]] || fail "a failed evaluation wrote its tables"
mkdir "$T/ideas2"
run 1 "$APPEAR" subspace suggest "$striped" "$T/bad/broken.png" --subspace "$T/fish.subspace" --out-dir "$T/ideas2"; stdout_has "1 failed"
stderr_has "$T/bad/broken.png"
[[ -s "$T/ideas2/stripedfish.png" && ! -e "$T/ideas2/broken.png" ]] || fail "suggest did not go past the bad file: $(ls "$T/ideas2")"
[[ ! -e "$T/bad/e.png" && ! -e "$T/bad/e-guidance.png" ]] || fail "a failed edit wrote its output: $(ls "$T/bad")"
cmp -s "$clown" "$T/bad/copy.png" || fail "the input named as output was overwritten"
no_temporaries "$T"
pass "bad input: named, exit 1 (usage 2), nothing written"
