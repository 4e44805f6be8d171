# The image filters against their golden images (tests/golden/), compared by the stock idiff at
# the OpenImageIO test suite's thresholds: fail if more than 0.02% of the pixels differ by more
# than 0.004, or any by more than 0.012. A deliberate change of a filter's output is accepted
# with APPEAR_UPDATE_GOLDEN=1 (scripts/test --update-golden), which rewrites the golden images;
# review them (they are EXR) before committing.
source "$(dirname "$0")/lib.sh"
: "${APPEAR_GOLDEN_FILTERS:?}" "${APPEAR_SOURCE:?}"
golden="$APPEAR_SOURCE/tests/golden"
"$APPEAR_GOLDEN_FILTERS" "$T" || fail "the golden filter program failed"
if [[ "${APPEAR_UPDATE_GOLDEN:-}" == 1 ]]; then
  mkdir -p "$golden"
  cp "$T"/*.exr "$golden"/
  pass "golden images rewritten in $golden: $(cd "$T" && ls *.exr | tr '\n' ' ')"
  exit 0
fi
for out in "$T"/*.exr; do
  name=$(basename "$out")
  [[ -f "$golden/$name" ]] || fail "no golden image $name (run scripts/test --update-golden)"
  idiff -fail 0.004 -failpercent 0.02 -hardfail 0.012 "$golden/$name" "$out" >"$T/idiff.log" 2>&1 \
    || fail "$name differs from its golden image: $(tail -6 "$T/idiff.log")"
done
# A changed filter must fail: a visibly different image does.
oiiotool "$T/recolour.exr" --mulc 1.02,1,1,1 -o "$T/changed.exr"
idiff -fail 0.004 -failpercent 0.02 -hardfail 0.012 "$golden/recolour.exr" "$T/changed.exr" >/dev/null 2>&1 \
  && fail "idiff accepted an image 2% redder"
pass "$(ls "$T"/*.exr | wc -l) filter outputs match their golden images (idiff)"
