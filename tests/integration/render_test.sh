# appear render (issue 17, point 7) on the samples' Cornell box and CGAL's bunny, checked with the
# real OpenImageIO tools: the EXR's layers by name, the layers summing to the beauty, the PNG and
# the JSON sidecar with the plan and the stats; the same image for any thread count; batches and
# shards; bad scenes and options refused with the input named and nothing written.
source "$(dirname "$0")/lib.sh"
cornell=$(need_sample cornell_box.json)
bunny=$(need_sample bunny00.off)
R=(--size 96x96)

# One frame: the files, the layers, the sidecar.
run 0 "$APPEAR" render "$cornell" --method path --spp 8 "${R[@]}" -o "$T/c.exr"
for f in c.exr c.png c.json; do [[ -s "$T/$f" ]] || fail "render wrote no $f"; done
iinfo -v "$T/c.exr" >"$T/info"
for ch in R G B emitted.R direct.G indirect_diffuse.B indirect_glossy.R albedo.G normal.X object.id depth.Z; do
  grep -qE "(^|[ ,])$ch \(" "$T/info" || fail "c.exr has no channel $ch: $(grep 'channel list' "$T/info")"
done
iinfo "$T/c.png" | grep -q "96 x   96" || fail "the PNG is not 96x96: $(iinfo "$T/c.png")"
[[ $(json_get "$T/c.json" '["stats"]["rays"] > 0') == True ]] || fail "no rays counted"
[[ $(json_get "$T/c.json" '["stats"]["spp"]') == 8 ]] || fail "not 8 spp"
[[ $(json_get "$T/c.json" '["plan"]["bounces"]') == 8 ]] || fail "the plan cut the Cornell box's bounces"
/usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); \
assert not [e for e in d['plan']['decisions'] if e['effect'] == 'glossy reflection'][0]['on']" "$T/c.json" \
  || fail "the plan calls the diffuse Cornell box glossy"
[[ $(json_get "$T/c.json" '["stats"]["convergence"][-1]["estimated_relative_error"] > 0') == True ]] \
  || fail "no error estimate after 8 samples"
pass "render writes the EXR with its named layers, the PNG and the sidecar with plan and stats"

# The parts sum to the beauty (half precision: a few thousandths), and the direct light of the
# Cornell box lies between nothing and everything.
layer() { echo "$1R,$1G,$1B"; }
oiiotool "$T/c.exr" --ch "$(layer emitted.)" "$T/c.exr" --ch "$(layer direct.)" --add \
  "$T/c.exr" --ch "$(layer indirect_diffuse.)" --add "$T/c.exr" --ch "$(layer indirect_glossy.)" --add \
  --chnames R,G,B -o "$T/sum.exr"
oiiotool "$T/c.exr" --ch R,G,B -o "$T/beauty.exr"
# Half precision: each part rounds to 1/2048 of itself, the light's 17 to under 0.01.
run 0 idiff -fail 0.03 "$T/sum.exr" "$T/beauty.exr"
mean_of() { oiiotool "$T/c.exr" --ch "$(layer "$1")" --printstats | sed -n "s/.*Avg: *//p" | head -1 | sed "s/ *(float)//"; }
/usr/bin/python3 -c "import sys; assert min(map(float, sys.argv[1].split())) > 0" "$(mean_of direct.)" \
  || fail "no direct light: $(mean_of direct.)"
/usr/bin/python3 -c "import sys; assert min(map(float, sys.argv[1].split())) > 0" "$(mean_of indirect_diffuse.)" \
  || fail "no indirect diffuse light: $(mean_of indirect_diffuse.)"
/usr/bin/python3 -c "import sys; assert max(map(float, sys.argv[1].split())) == 0" "$(mean_of indirect_glossy.)" \
  || fail "glossy light in a diffuse box: $(mean_of indirect_glossy.)"
pass "emitted + direct + indirect diffuse + indirect glossy = beauty"

# The image does not depend on the thread count.
run 0 "$APPEAR" render "$cornell" --method path --spp 4 "${R[@]}" --threads 1 -o "$T/t1.exr"
run 0 "$APPEAR" render "$cornell" --method path --spp 4 "${R[@]}" --threads 2 -o "$T/t2.exr"
run 0 idiff -a "$T/t1.exr" "$T/t2.exr"
pass "one thread and two give the same EXR"

# Methods: direct and the gather reference; a time budget stops early and says so.
run 0 "$APPEAR" render "$cornell" --method direct --light-samples 9 "${R[@]}" -o "$T/d.exr"
[[ $(json_get "$T/d.json" '["plan"]["bounces"]') == 1 ]] || fail "direct light with more than one reflection"
run 0 "$APPEAR" render "$cornell" --method gather --spp 4 "${R[@]}" -o "$T/g.exr"
[[ $(json_get "$T/g.json" '["plan"]["requested_bounces"]') == 2 ]] || fail "the gather's default is not one indirect bounce"
run 0 "$APPEAR" render "$cornell" --method path --spp 100000 --time-budget 1 "${R[@]}" -o "$T/b.exr"
[[ $(json_get "$T/b.json" '["stats"]["stopped_by_time_budget"]') == True ]] || fail "the budget did not stop it"
[[ $(json_get "$T/b.json" '["stats"]["seconds"]["render"] < 3') == True ]] \
  || fail "a 1 s budget took $(json_get "$T/b.json" '["stats"]["seconds"]["render"]') s"
pass "direct, gather and a time budget"

# A scene without cameras (an OFF file) is framed; batches over folders, shards and --camera.
mkdir "$T/scenes"
/usr/bin/python3 - "$cornell" "$T/scenes/box.json" <<'PY'
import json, os, sys
scene = json.load(open(sys.argv[1]))
for m in scene["meshes"]:
    m["file"] = os.path.normpath(os.path.join(os.path.dirname(sys.argv[1]), m["file"]))
json.dump(scene, open(sys.argv[2], "w"))
PY
cp "$bunny" "$T/scenes/bunny.off"
run 0 "$APPEAR" render "$T/scenes" --method direct "${R[@]}" --shard 0/2 --out-dir "$T/s0"
run 0 "$APPEAR" render "$T/scenes" --method direct "${R[@]}" --shard 1/2 --out-dir "$T/s1"
[[ $(ls "$T"/s0/*.exr "$T"/s1/*.exr | wc -l) == 2 ]] || fail "two shards did not render the two scenes"
stdout_has "1 of 1 scene done"
run 0 "$APPEAR" render "$bunny" --method direct "${R[@]}" --camera all -o "$T/bunny.exr"
[[ -s "$T/bunny.exr" ]] || fail "the bunny (no cameras in an OFF file) was not framed"
pass "scenes without cameras are framed; --shard and --out-dir over a folder of scenes"

# An environment-lit scene (blender-data's sunset over the bunny), when it was fetched: its
# panorama's negative values are said, and the plan names the environment.
sunset=$(find "$APPEAR_SAMPLES/scenes" -name bunny_sunset.json | head -1)
if [[ -n "$sunset" ]]; then
  run 0 "$APPEAR" render "$sunset" --spp 2 "${R[@]}" -o "$T/sunset.exr"
  stderr_has "negative values"
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); \
assert [e for e in d['plan']['decisions'] if e['effect'] == 'environment'][0]['on']" "$T/sunset.json" \
    || fail "the plan does not name the environment"
  pass "the sunset scene: an environment map, its negative texels said"
fi

# Bad input: named, exit 1 (2 for usage), nothing written.
mkdir "$T/dest"
empty_out() { [[ -z "$(ls -A "$T/dest")" ]] || fail "partial output: $(ls -A "$T/dest")"; }
printf 'v 0 0 0\nv 1 0 0\nv 1e400 1 0\nf 1 2 3\n' >"$T/nan.obj"  # tinyobjloader reads nan as 0
printf '# nothing\n' >"$T/empty.obj"
printf '{"appear_scene": 1, "meshes": [{"file": "%s"}], "cameras": [{"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 40}]}\n' "$bunny" >"$T/misspelt.json"
printf '{"appear_scene": 1, "meshes": [{"file": "%s"}],' "$bunny" >"$T/truncated.json"
run 1 "$APPEAR" render "$T/nan.obj" -o "$T/dest/x.exr"; stderr_has "$T/nan.obj"; stderr_has "finite"
run 1 "$APPEAR" render "$T/empty.obj" -o "$T/dest/x.exr"; stderr_has "$T/empty.obj"
run 1 "$APPEAR" render "$T/misspelt.json" -o "$T/dest/x.exr"; stderr_has "cameras[0].fov"
run 1 "$APPEAR" render "$T/truncated.json" -o "$T/dest/x.exr"; stderr_has "$T/truncated.json"
run 1 "$APPEAR" render "$cornell" --camera 5 -o "$T/dest/x.exr"; stderr_has "camera 5 asked for"
run 1 "$APPEAR" render "$cornell" --size 99999x10 -o "$T/dest/x.exr"; stderr_has "each side must be in [1, 16384]"
run 1 "$APPEAR" render "$cornell" "${R[@]}" --spp 1 -o "$T/dest/x.png"; stderr_has "give a .exr name"
run 2 "$APPEAR" render "$cornell" --size 0x0 -o "$T/dest/x.exr"; stderr_has "WIDTHxHEIGHT"
run 2 "$APPEAR" render "$cornell" --camera first -o "$T/dest/x.exr"; stderr_has "camera index"
run 2 "$APPEAR" render "$cornell" --method photon -o "$T/dest/x.exr"; stderr_has "photon"
run 2 "$APPEAR" render "$cornell" --spp 0 -o "$T/dest/x.exr"; stderr_has "--spp"
empty_out
no_temporaries "$T/dest"
pass "bad scenes and options: the input named, nothing written"
