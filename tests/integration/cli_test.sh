# The appear command: help, versions, exit codes, the color verb.
source "$(dirname "$0")/lib.sh"

run 0 "$APPEAR" --help
stdout_has "Exit codes"
grep -q "demo" "$T/out" && fail "appear --help still lists the demo"
for verb in version color diff manifold compress decompress suggest stylize subspace ocio wb render "scene inspect" "scene export"; do
  read -r -a words <<<"$verb"
  run 0 "$APPEAR" "${words[@]}" --help
  stdout_has "Example"
done
pass "help for every verb, with examples"

# One spelling per option: --output (the manifold verbs' former spelling) is refused with -o/--out.
run 2 "$APPEAR" manifold build "$T/x.png" --class x --output "$T/x.cmf"
stderr_has "use -o/--out"
[[ ! -e "$T/x.cmf" ]] || fail "--output wrote $T/x.cmf"
pass "--output is refused with the spelling every verb uses"

# The report left the shipped command: the old verb says where it went.
run 2 "$APPEAR" demo --out "$T/r"
stderr_has "scripts/report"
[[ ! -e "$T/r" ]] || fail "appear demo wrote $T/r"
pass "appear demo points to scripts/report"

# The overview promises only what the binary does: the 3D capabilities add their words when
# their verbs exist.
run 0 "$APPEAR" --help
for missing in "radiance" "light-field" "light field" "material transfer"; do
  if grep -qiF "$missing" "$T/out"; then
    grep -qE "^  (render|slf|style|cache)" "$T/out" || fail "--help announces '$missing', which no verb does"
  fi
done
stdout_has "3 internal"
pass "appear --help describes only what is there, with every exit code"

run 0 "$APPEAR" version
for lib in OpenImageIO OpenColorIO VTK OpenMesh Eigen oneTBB CLI11 fmt; do stdout_has "$lib"; done
run 0 "$APPEAR" version --json
/usr/bin/python3 -c "import json; d=json.load(open('$T/out')); assert 'OpenImageIO' in d['libraries']" ||
  fail "version --json"
pass "version lists every linked library"

run 2 "$APPEAR"
run 2 "$APPEAR" no-such-verb
run 2 "$APPEAR" color delta-e --lab 1 2 3
run 2 "$APPEAR" color convert --from nope --to lab 1 2 3
run 2 "$APPEAR" diff only-one.png
pass "usage errors exit 2"

run 0 "$APPEAR" color delta-e --lab 50 2.6772 -79.7751 50 0 -82.7485
[[ "$(cat "$T/out")" == "2.0425" ]] || fail "delta-e printed $(cat "$T/out")"
run 0 "$APPEAR" color delta-e --srgb255 128 128 128 128 128 128
[[ "$(cat "$T/out")" == "0.0000" ]] || fail "identical colours"
run 0 "$APPEAR" color delta-e --formula 76 --lab 50 0 0 53 4 0
[[ "$(cat "$T/out")" == "5.0000" ]] || fail "CIE76"
run 0 "$APPEAR" color convert --from srgb255 --to lab 255 255 255
read -r L a b <"$T/out"
/usr/bin/python3 -c "assert abs($L-100)<1e-4 and abs($a)<1e-4 and abs($b)<1e-4" || fail "white is $L $a $b"
run 0 "$APPEAR" color convert --from lab --to srgb255 53.389 0 0
read -r r g b <"$T/out"
/usr/bin/python3 -c "assert abs($r-127.5)<0.1 and abs($r-$g)<1e-3" || fail "mid grey is $r $g $b"
pass "color verb values"
