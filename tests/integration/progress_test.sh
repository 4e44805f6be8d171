# Progress on long work (issue 15, point 5): a bar with the time left when stdout and stderr are
# terminals (run under script(1), which gives the command a pseudo-terminal), nothing in a pipe
# or with --quiet; batch lines carry counts and the time left; the exact look says when the table
# would have been faster.
source "$(dirname "$0")/lib.sh"
command -v script >/dev/null || skip "script(1) missing (bsdutils)"
spectra=$(dirname "$(need_sample sur_vrhel.mat)")
apple=$(need_sample apple.jpg)
# tty CMD...: runs CMD on a pseudo-terminal, its output (carriage returns as line ends) in $T/tty.
tty() { script -qec "$(printf '%q ' "$@")" /dev/null | tr '\r' '\n' >"$T/tty"; }

tty "$APPEAR" wb evaluate --spectra "$spectra" --label skin --scenes 24
grep -aq "white balance scenes .*100% .* in all" "$T/tty" || fail "no finished bar: $(cat "$T/tty")"
grep -aq "calibration scenes .*100% .* in all" "$T/tty" || fail "no calibration bar: $(cat "$T/tty")"
[[ $(grep -ac "100%" "$T/tty") == 2 ]] || fail "each finished bar (scenes, calibration) is drawn once: $(cat "$T/tty")"
grep -aq "white balance on spectral ground truth" "$T/tty" || fail "the report is missing"
tty "$APPEAR" wb evaluate --spectra "$spectra" --label skin --scenes 24 --quiet
if grep -aq "\[#" "$T/tty"; then fail "--quiet drew a bar: $(cat "$T/tty")"; fi
run 0 "$APPEAR" wb evaluate --spectra "$spectra" --label skin --scenes 24
if grep -aq "\[#" "$T/err" "$T/out"; then fail "a bar in a pipe: $(cat "$T/err")"; fi
pass "wb evaluate draws a bar on a terminal only, and not with --quiet"

oiiotool "$apple" --resize 64x48 -o "$T/a.png"
"$APPEAR" manifold build "$T/a.png" --class fruit --dim 1 --mask none -o "$T/f.cmf" \
  >/dev/null 2>&1 || fail "manifold build failed"
tty "$APPEAR" ocio bake "$T/f.cmf" --size 33 --out-dir "$T/looks"
grep -aq "look table .*100%" "$T/tty" || fail "ocio bake drew no bar: $(cat "$T/tty")"

mkdir "$T/many"
for k in 1 2 3; do cp "$T/a.png" "$T/many/a$k.png"; done
run 0 "$APPEAR" wb "$T/many" --method grey-world --out-dir "$T/wb"
stderr_has "wb: [1/3] "
grep -q "\[1/3\] .*, about [0-9]*:[0-9][0-9] left" "$T/err" || fail "no time left: $(cat "$T/err")"
if grep -q "\[3/3\] .* left" "$T/err"; then fail "the last image has nothing left: $(cat "$T/err")"; fi
run 0 "$APPEAR" wb "$T/many" --method grey-world --out-dir "$T/wb2" --quiet
if grep -q "\[1/3\]" "$T/err"; then fail "--quiet printed per-image lines: $(cat "$T/err")"; fi
stdout_has "wb: 3 of 3 images done, 0 failed"
pass "batch lines carry counts and the time left; --quiet keeps only the summary"

# The exact look on a 5 Mpixel image takes seconds: the hint names the table.
oiiotool "$apple" --resize 2600x2000 -o "$T/big.png"
run 0 "$APPEAR" ocio apply "$T/f.cmf" "$T/big.png" -o "$T/big-exact.png"
stderr_has "--quality table applies it within ~0.1 CIEDE2000"
run 0 "$APPEAR" ocio apply "$T/f.cmf" "$T/big.png" --quality table -o "$T/big-table.png"
if grep -q "quality table applies" "$T/err"; then fail "the hint after a table run"; fi
pass "the exact look's hint"
