# appear scene inspect / export (issue 17, point 2): the samples' Cornell box written back as OBJ +
# MTL + a scene file, read by VTK's own vtkOBJImporter (Debian's python3-vtk9) with every
# triangle and its material's colour; byte-stable; renders the same as the original; bad input
# named with nothing written. (Blender's importer reads the same files in the external tier.)
source "$(dirname "$0")/lib.sh"
cornell=$(need_sample cornell_box.json)

run 0 "$APPEAR" scene inspect "$cornell"
stdout_has "tall_block"
stdout_has "emits 17 12 4"
stdout_has "area lights                  on"
run 0 "$APPEAR" scene inspect "$cornell" --json
[[ $(json_get "$T/out" '["triangles"]') == 36 ]] || fail "inspect --json: not 36 triangles"
pass "scene inspect lists objects, materials, lights and the plan"

run 0 "$APPEAR" scene export "$cornell" -o "$T/a/box.obj"
run 0 "$APPEAR" scene export "$T/a/box.json" -o "$T/b/box.obj"
for f in box.obj box.mtl box.json; do cmp "$T/a/$f" "$T/b/$f" || fail "$f changed on a second export"; done
pass "an export of the export is byte-identical"

/usr/bin/python3 - "$T/a/box.obj" "$T/a/box.mtl" >"$T/vtk" 2>&1 <<'PY' || fail "vtkOBJImporter: $(cat "$T/vtk")"
import sys, vtk
imp = vtk.vtkOBJImporter()
imp.SetFileName(sys.argv[1]); imp.SetFileNameMTL(sys.argv[2])
win = vtk.vtkRenderWindow(); win.SetOffScreenRendering(1)
ren = vtk.vtkRenderer(); win.AddRenderer(ren)
imp.SetRenderWindow(win); imp.Update()
actors = ren.GetActors(); actors.InitTraversal()
triangles, colours = 0, set()
for _ in range(actors.GetNumberOfItems()):
    a = actors.GetNextActor()
    triangles += a.GetMapper().GetInput().GetNumberOfPolys()
    colours.add(tuple(round(c, 3) for c in a.GetProperty().GetDiffuseColor()))
assert triangles == 36, triangles
for kd in [(0.73, 0.73, 0.73), (0.63, 0.065, 0.05), (0.14, 0.45, 0.091)]:
    assert kd in colours, (kd, colours)
print("vtk:", triangles, "triangles")
PY
pass "VTK's vtkOBJImporter reads the export: 36 triangles, the walls' colours"

run 0 "$APPEAR" render "$cornell" --method direct --size 48x48 -o "$T/r0.exr"
run 0 "$APPEAR" render "$T/a/box.json" --method direct --size 48x48 -o "$T/r1.exr"
run 0 idiff -fail 1e-3 "$T/r0.exr" "$T/r1.exr"
pass "the export renders as the original"

mkdir "$T/dest"
run 2 "$APPEAR" scene export "$cornell" -o "$T/dest/box.ply"; stderr_has "give a .obj name"
run 1 "$APPEAR" scene export "$T/none.json" -o "$T/dest/box.obj"; stderr_has "$T/none.json"
run 1 "$APPEAR" scene inspect "$T/none.json"; stderr_has "$T/none.json"
: >"$T/plainfile"
run 1 "$APPEAR" scene export "$cornell" -o "$T/plainfile/box.obj"; stderr_has "plainfile"
[[ -z "$(ls -A "$T/dest")" ]] || fail "partial output: $(ls -A "$T/dest")"
pass "bad scene paths and outputs: named, nothing written"
