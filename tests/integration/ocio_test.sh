# appear ocio bake / config / apply with the real OpenColorIO tools: the baked config passes
# ociocheck, and stock ocioconvert and oiiotool applying it match the direct ManifoldTransform
# (mean CIEDE2000 <= 0.3, max <= 1.5 per photograph at 65^3).
source "$(dirname "$0")/lib.sh"
command -v ociocheck >/dev/null || skip "ociocheck not installed"
command -v ocioconvert >/dev/null || skip "ocioconvert not installed"
fruit=$(dirname "$(need_sample Apricot_whole.png)")
"$APPEAR" manifold build "$fruit" --class fruit --dim 1 --method som -o "$T/fruit.cmf" >/dev/null

mkdir "$T/looks"
"$APPEAR" ocio bake "$T/fruit.cmf" --strength 0.7 --size 65 --json --out-dir "$T/looks" >"$T/bake.json" 2>/dev/null
for f in config.ocio fruit_project.clf fruit_project.cube; do [[ -s "$T/looks/$f" ]] || fail "bake did not write $f"; done
ociocheck --iconfig "$T/looks/config.ocio" >"$T/check.txt" 2>&1 || fail "ociocheck failed: $(cat "$T/check.txt")"
grep -q "^passed" "$T/check.txt" || fail "ociocheck did not pass: $(cat "$T/check.txt")"
grep -qi "error" "$T/check.txt" && fail "ociocheck reported errors: $(cat "$T/check.txt")"
pass "ociocheck passes on the baked config"

# The same photographs three ways: the direct transform (appear ocio apply), stock ocioconvert
# with the config, stock oiiotool --colorconvert with the config. Alpha is dropped first: OCIO
# tools and appear treat premultiplication differently, which is not what is compared here.
cmp_de() {  # cmp_de A B LABEL: mean and max CIEDE2000 within the budget
  "$APPEAR" diff "$1" "$2" --json >"$T/d.json"
  local mean max
  mean=$(json_get "$T/d.json" "['delta_e00']['mean']"); max=$(json_get "$T/d.json" "['delta_e00']['max']")
  /usr/bin/python3 -c "import sys; sys.exit(0 if $mean <= 0.3 and $max <= 1.5 else 1)" ||
    fail "$3: mean $mean, max $max (budget 0.3 / 1.5)"
  echo "  $3: mean $mean max $max"
}
n=0
for photo in Apricot_whole.png Cherry_Stella.png Strawberry2.png; do
  stem=${photo%.png}
  oiiotool "$fruit/$photo" --ch R,G,B -o "$T/$stem.png"
  oiiotool "$fruit/$photo" --ch R,G,B -d float -o "$T/$stem.srgb.exr"  # sRGB-encoded values
  "$APPEAR" ocio apply "$T/fruit.cmf" "$T/$stem.png" --strength 0.7 --type float -o "$T/$stem.direct.exr" 2>/dev/null
  OCIO="$T/looks/config.ocio" ocioconvert "$T/$stem.srgb.exr" sRGB "$T/$stem.ocioconvert.exr" fruit_project >/dev/null
  oiiotool --colorconfig "$T/looks/config.ocio" "$T/$stem.srgb.exr" --colorconvert sRGB fruit_project \
    -d float -o "$T/$stem.oiiotool.exr"
  cmp_de "$T/$stem.ocioconvert.exr" "$T/$stem.direct.exr" "$stem ocioconvert vs direct"
  cmp_de "$T/$stem.oiiotool.exr" "$T/$stem.direct.exr" "$stem oiiotool vs direct"
  n=$((n + 1))
done
pass "$n photographs: ocioconvert and oiiotool match the direct transform"

# The .cube (1D shaper + 3D table, no inverse shaper) through ocioconvert --lut on linear input.
stem=Apricot_whole
oiiotool --colorconfig "$T/looks/config.ocio" "$T/$stem.srgb.exr" --colorconvert sRGB "Linear Rec.709" -d float -o "$T/$stem.lin.exr"
ocioconvert --lut "$T/looks/fruit_project.cube" "$T/$stem.lin.exr" "$T/$stem.cube.exr" >/dev/null
cmp_de "$T/$stem.cube.exr" "$T/$stem.direct.exr" "$stem .cube vs direct"
pass ".cube through ocioconvert --lut matches the direct transform"

# The sRGB variant of the look space and the display view exist and apply.
OCIO="$T/looks/config.ocio" ocioconvert "$T/$stem.srgb.exr" sRGB "$T/$stem.view.exr" sRGB fruit_project >/dev/null 2>&1 ||
  OCIO="$T/looks/config.ocio" ocioconvert --view "$T/$stem.srgb.exr" sRGB "$T/$stem.view.exr" sRGB fruit_project >/dev/null
[[ -s "$T/$stem.view.exr" ]] || fail "the display view did not apply"
pass "the look's display view applies"

# A studio config gets the looks added to a copy; the original stays byte for byte.
mkdir -p "$T/studio/luts" "$T/out2"
cat >"$T/studio/config.ocio" <<'OCIO_EOF'
ocio_profile_version: 2
search_path: luts
roles:
  reference: lin_rec709
  scene_linear: lin_rec709
  default: lin_rec709
  data: raw
displays:
  sRGB:
    - !<View> {name: Raw, colorspace: raw}
active_displays: [sRGB]
active_views: [Raw]
colorspaces:
  - !<ColorSpace> {name: lin_rec709, family: studio, encoding: scene-linear}
  - !<ColorSpace> {name: raw, family: studio, isdata: true}
OCIO_EOF
ociocheck --iconfig "$T/studio/config.ocio" >/dev/null 2>&1 || fail "the test's own studio config does not validate"
before=$(sha256sum "$T/studio/config.ocio")
"$APPEAR" ocio config "$T/fruit.cmf" --strength 0.7 --style project --base "$T/studio/config.ocio" --out-dir "$T/out2" >/dev/null 2>&1
[[ $(sha256sum "$T/studio/config.ocio") == "$before" ]] || fail "the base config was modified"
ociocheck --iconfig "$T/out2/config.ocio" >"$T/check2.txt" 2>&1 || fail "ociocheck failed on the extended config: $(cat "$T/check2.txt")"
grep -q "lin_rec709" "$T/out2/config.ocio" || fail "the base's colour spaces were lost"
grep -q "fruit_project" "$T/out2/config.ocio" || fail "the look was not added"
OCIO="$T/out2/config.ocio" ocioconvert "$T/$stem.lin.exr" lin_rec709 "$T/$stem.studio.exr" fruit_project >/dev/null
cmp_de "$T/$stem.studio.exr" "$T/$stem.direct.exr" "$stem studio config vs direct"
pass "ocio config extends a copy of a studio config"

# Encode/decode through OCIO: the coordinates space round-trips colours inside the tube around the
# manifold (here the manifold's own colours, as a strip; far colours clamp at the table's
# offset range of +-50, documented in docs/ocio.md).
mkdir "$T/enc"
"$APPEAR" ocio bake "$T/fruit.cmf" --style encode --size 65 --out-dir "$T/enc" >/dev/null 2>&1
ociocheck --iconfig "$T/enc/config.ocio" >/dev/null 2>&1 || fail "ociocheck failed on the encode config"
"$APPEAR" manifold inspect "$T/fruit.cmf" --strip "$T/strip.png" >/dev/null
oiiotool "$T/strip.png" --ch R,G,B -d float -o "$T/strip.srgb.exr"
OCIO="$T/enc/config.ocio" ocioconvert "$T/strip.srgb.exr" sRGB "$T/coords.exr" fruit_encode >/dev/null
OCIO="$T/enc/config.ocio" ocioconvert "$T/coords.exr" fruit_encode "$T/back.exr" sRGB >/dev/null
"$APPEAR" diff "$T/back.exr" "$T/strip.srgb.exr" --encoding srgb --json >"$T/rt.json"
rt=$(json_get "$T/rt.json" "['delta_e00']['mean']")
/usr/bin/python3 -c "import sys; sys.exit(0 if $rt <= 0.5 else 1)" || fail "encode/decode through OCIO: mean dE $rt"
pass "encode then decode through stock OCIO returns the manifold's colours (mean dE $rt)"
