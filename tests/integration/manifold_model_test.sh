# appear manifold build from textured 3D models (thesis §7.2.1): only the texels the surface
# shows are sampled. A known answer (a texture half red, half green, the model's UVs on the red
# half only: the manifold is red), an independent count of the covered texels on a real model
# (assimp-testmodels' spider, textures named the Windows way), and bad models refused cleanly.
source "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null || skip "python3 not installed"
"$APPEAR" scene inspect --help >/dev/null 2>&1 || skip "appear built without the mesh adapter"

# The known answer: a 64 x 64 texture, a dark-to-light red ramp on the left, green on the right.
oiiotool --pattern fill:top=0.25,0.02,0.02:bottom=0.95,0.35,0.3 32x64 3 \
  --pattern constant:color=0.1,0.7,0.15 32x64 3 --mosaic 2x1 -d uint8 -o "$T/halves.png"
cat >"$T/half.mtl" <<'EOF'
newmtl painted
Kd 1 1 1
map_Kd halves.png
EOF
cat >"$T/half.obj" <<'EOF'
mtllib half.mtl
o panel
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 0.5 0
vt 0.5 1
vt 0 1
usemtl painted
f 1/1 2/2 3/3 4/4
EOF
before=$(sha256sum "$T/half.obj" "$T/half.mtl" "$T/halves.png")
mkdir "$T/masks"
# --mask none is for photographs: a model is always masked by its coverage.
run 0 "$APPEAR" manifold build "$T/half.obj" --class red --mask none --masks-out "$T/masks" \
  --json -o "$T/red.cmf"
python3 - "$T/out" <<'EOF' || fail "the model's report: $(cat "$T/out")"
import json, sys
row = json.load(open(sys.argv[1]))["per_image"][0]
assert row["kind"] == "model" and row["mask"] == "coverage", row
assert row["covered_texels"] == 32 * 64, row
EOF
[[ -f "$T/masks/half.mask.png" ]] || fail "--masks-out wrote no coverage mask"
oiiotool "$T/masks/half.mask.png" --printstats 2>&1 | grep -q "Stats Avg: 127.50 (of 255)" ||
  fail "the coverage mask is not the left half: $(oiiotool "$T/masks/half.mask.png" --printstats)"
[[ "$(sha256sum "$T/half.obj" "$T/half.mtl" "$T/halves.png")" == "$before" ]] || fail "inputs changed"

# Every palette colour of the model's manifold is red; the whole texture's (the control, which
# shows the test can tell) has a green one.
"$APPEAR" manifold palette "$T/red.cmf" -n 8 -o "$T/red.gpl" >/dev/null
"$APPEAR" manifold build "$T/halves.png" --class all --mask none -o "$T/all.cmf" >/dev/null
"$APPEAR" manifold palette "$T/all.cmf" -n 8 -o "$T/all.gpl" >/dev/null
colours() { grep -E '^ *[0-9]+ +[0-9]+ +[0-9]+' "$1"; }
[[ $(colours "$T/red.gpl" | wc -l) == 8 ]] || fail "palette: $(cat "$T/red.gpl")"
colours "$T/red.gpl" | awk '{ if (!($1 > $2 + 40 && $1 > $3 + 40)) { print "not red: " $0; bad = 1 } }
  END { exit bad }' || fail "the model's manifold holds colours from outside its UVs"
colours "$T/all.gpl" | awk '$2 > $1 + 40 { found = 1 } END { exit !found }' ||
  fail "the control (the whole texture) has no green: $(cat "$T/all.gpl")"
pass "a model gives the colours its UVs cover, not the rest of its texture"

# Texture names written on Windows (.\\halves.png) are found with '/'; scene inspect names them.
sed 's#map_Kd halves.png#map_Kd .\\halves.png#' "$T/half.mtl" >"$T/windows.mtl"
grep -qF 'map_Kd .\halves.png' "$T/windows.mtl" || fail "test setup: $(cat "$T/windows.mtl")"
sed 's/half.mtl/windows.mtl/' "$T/half.obj" >"$T/windows.obj"
run 0 "$APPEAR" scene inspect "$T/windows.obj"; stdout_has "kd_texture halves.png"
run 0 "$APPEAR" manifold build "$T/windows.obj" --class red -o "$T/windows.cmf"

# A real model: the covered texels as an independent rasteriser (tinyobjloader + barycentric
# tests in numpy) counts them, within 0.1% (edge texels may fall either way).
spider=""
if [[ -d "${APPEAR_SAMPLES:-}" ]]; then spider=$(find "$APPEAR_SAMPLES" -name spider.obj | head -1); fi
if [[ -n "$spider" ]] && /usr/bin/python3 -c "import tinyobjloader, numpy" 2>/dev/null; then
  run 0 "$APPEAR" manifold build "$spider" --class spider --json -o "$T/spider.cmf"
  cp "$T/out" "$T/spider.json"
  /usr/bin/python3 "$(dirname "$0")/uv_coverage.py" "$spider" >"$T/independent.json"
  python3 - "$T/spider.json" "$T/independent.json" <<'EOF' || fail "spider coverage differs"
import json, sys
ours = json.load(open(sys.argv[1]))["per_image"][0]["covered_texels"]
theirs = json.load(open(sys.argv[2]))["covered_texels"]
print(f"spider: appear {ours} covered texels, independent count {theirs}")
assert abs(ours - theirs) <= 1e-3 * theirs, (ours, theirs)
EOF
  pass "the spider's coverage matches an independent count"
else
  echo "note: assimp-testmodels' spider.obj not fetched or python3-tinyobjloader missing: real-model check not run"
fi

# Bad models: a message naming the file and the problem, exit 1, nothing written.
out="$T/bad.d" && mkdir "$out"
check_clean() { [[ -z "$(ls -A "$out")" ]] || fail "partial output left: $(ls -A "$out")"; }
sed '/map_Kd/d' "$T/half.mtl" >"$T/plain.mtl"
sed 's/half.mtl/plain.mtl/' "$T/half.obj" >"$T/plain.obj"
run 1 "$APPEAR" manifold build "$T/plain.obj" --class x -o "$out/m.cmf"
stderr_has "$T/plain.obj: no material its triangles use has a colour texture"; check_clean
grep -v '^vt\|^f' "$T/half.obj" >"$T/nouv.obj" && echo "f 1 2 3 4" >>"$T/nouv.obj"
run 1 "$APPEAR" manifold build "$T/nouv.obj" --class x -o "$out/m.cmf"
stderr_has "$T/nouv.obj: material 'painted': kd texture"; stderr_has "needs texture coordinates, and the mesh has none"
check_clean
sed 's/halves.png/gone.png/' "$T/half.mtl" >"$T/gone.mtl"
sed 's/half.mtl/gone.mtl/' "$T/half.obj" >"$T/gone.obj"
run 1 "$APPEAR" manifold build "$T/gone.obj" --class x -o "$out/m.cmf"
stderr_has "$T/gone.obj"; stderr_has "gone.png"; check_clean
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$T/tri.off"
run 1 "$APPEAR" manifold build "$T/tri.off" --class x -o "$out/m.cmf"
stderr_has "$T/tri.off: no material its triangles use has a colour texture"; check_clean
# In a batch the bad model is skipped and named; the good one still counts; exit 1.
run 1 "$APPEAR" manifold build "$T/half.obj" "$T/plain.obj" --class x -o "$T/batch.cmf"
stderr_has "$T/plain.obj"; stderr_has "1 input of 2 skipped"
[[ -f "$T/batch.cmf" ]] || fail "the good model's manifold was not written"
# A folder of models gives its models, not the textures beside them as photographs.
mkdir "$T/models" && cp "$T/half.obj" "$T/half.mtl" "$T/halves.png" "$T/models/"
run 0 "$APPEAR" manifold build "$T/models" --class red --json -o "$T/folder.cmf"
python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['per_image']; assert [x.get('kind') for x in r] == ['model'], r" "$T/out" ||
  fail "a folder of a model and its texture: $(cat "$T/out")"
pass "bad models refused, named, nothing written"
