# cmf.imageio.so: stock iinfo and oiiotool open .cmf files through OIIO's plugin search path
# (OIIO_LIBRARY_PATH, and the plugin_searchpath attribute).
source "$(dirname "$0")/lib.sh"
: "${APPEAR_OIIO_PLUGINS:?APPEAR_OIIO_PLUGINS must name the folder holding cmf.imageio.so}"
lemon=$(need_sample lemon.png)
"$APPEAR" manifold build "$lemon" --class lemon --keep 1 --dim 1 -o "$T/lemon.cmf" >/dev/null
"$APPEAR" manifold build "$lemon" --class lemon --keep 1 --dim 2 --method mds -o "$T/patch.cmf" >/dev/null

OIIO_LIBRARY_PATH="$APPEAR_OIIO_PLUGINS" iinfo -v "$T/lemon.cmf" >"$T/info.txt"
grep -q "128 x    1, 3 channel, float cmf" "$T/info.txt" || fail "iinfo: $(cat "$T/info.txt")"
grep -q 'appear:class: "lemon"' "$T/info.txt" || fail "no class attribute: $(cat "$T/info.txt")"
grep -q 'appear:method: "som"' "$T/info.txt" || fail "no method attribute"
grep -q "appear:density" "$T/info.txt" || fail "no density attribute"
OIIO_LIBRARY_PATH="$APPEAR_OIIO_PLUGINS" iinfo "$T/patch.cmf" | grep -q "32 x   32, 3 channel, float cmf" || fail "a 2D manifold is not 32 x 32"
pass "iinfo reads curves and patches with their metadata"

OIIO_LIBRARY_PATH="$APPEAR_OIIO_PLUGINS" oiiotool "$T/lemon.cmf" -o "$T/strip.png"
iinfo "$T/strip.png" | grep -q "128 x    1, 3 channel" || fail "strip.png: $(iinfo "$T/strip.png")"
# The strip is the manifold: not a constant colour, and a lemon is yellowish (R, G > B on average).
oiiotool "$T/strip.png" --printstats >"$T/stats.txt"
avg=$(grep "Stats Avg" "$T/stats.txt" | head -1)
read -r r g b < <(echo "$avg" | sed 's/.*Avg: //; s/(.*//')
/usr/bin/python3 -c "import sys; sys.exit(0 if $r > $b and $g > $b else 1)" || fail "the strip is not lemon-coloured: $avg"
grep "Stats StdDev" "$T/stats.txt" | grep -vq "StdDev: 0.000000 0.000000 0.000000" || fail "the strip is constant"
pass "oiiotool lemon.cmf -o strip.png writes the manifold strip"

# The plugin_searchpath attribute works as well as the environment.
oiiotool --oiioattrib plugin_searchpath "$APPEAR_OIIO_PLUGINS" "$T/patch.cmf" -o "$T/patch.exr"
iinfo "$T/patch.exr" | grep -q "32 x   32" || fail "patch.exr"
pass "oiiotool --oiioattrib plugin_searchpath reads a patch"

# A damaged file: a message, a failing exit, nothing written.
head -c 50 "$T/lemon.cmf" >"$T/cut.cmf"
set +e
OIIO_LIBRARY_PATH="$APPEAR_OIIO_PLUGINS" oiiotool "$T/cut.cmf" -o "$T/cut.png" >"$T/out" 2>"$T/err"
code=$?
set -e
[[ $code != 0 ]] || fail "oiiotool accepted a truncated .cmf"
grep -q "truncated" "$T/err" "$T/out" || fail "no message about the truncation: $(cat "$T/err" "$T/out")"
[[ ! -e "$T/cut.png" ]] || fail "an output was written from a truncated .cmf"
pass "a truncated .cmf is refused with a message"
