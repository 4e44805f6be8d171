# Exit codes as the README says (issue 15, point 6), walked over every verb with the same matrix:
# --help exits 0; no arguments, an unknown option and an out-of-range number are usage errors
# (exit 2, the message in words); a missing input file is bad input (exit 1, the file named),
# and nothing is written.
source "$(dirname "$0")/lib.sh"
apple=$(need_sample apple.jpg)
oiiotool "$apple" --resize 48x36 -o "$T/img.png"
"$APPEAR" manifold build "$T/img.png" --class fruit --dim 1 --mask none -o "$T/good.cmf" \
  >/dev/null 2>&1 || fail "manifold build failed"
out="$T/written" && mkdir "$out"
M="$T/no such input.png" C="$T/no such manifold.cmf" S="$T/no such.subspace"

# verb|arguments naming one missing input (everything else complete)|the missing path
missing=(
  "diff|$M|$T/img.png|$M"
  "manifold histogram|$M|-o|$out/h.cmh|$M"
  "manifold build|$M|--class|x|-o|$out/m.cmf|$M"
  "manifold merge|$T/no such.cmh|-o|$out/m.cmh|$T/no such.cmh"
  "manifold inspect|$C|$C"
  "manifold palette|$C|-o|$out/p.gpl|$C"
  "manifold family|--class|x|--member|0:$M|-o|$out/f.json|$M"
  "manifold family-at|$T/no such.json|--at|0|-o|$out/m.cmf|$T/no such.json"
  "compress|$M|--class|$T/good.cmf|-o|$out/c.apc|$M"
  "compress|$T/img.png|--class|$C|-o|$out/c.apc|$C"
  "decompress|$T/no such.apc|-o|$out/d.png|$T/no such.apc"
  "suggest|$M|--class|$T/good.cmf|-o|$out/s.png|$M"
  "suggest|$T/img.png|--class|$C|-o|$out/s.png|$C"
  "stylize|$M|--class|$T/good.cmf|-o|$out/s.png|$M"
  "stylize|$T/img.png|--class|$C|-o|$out/s.png|$C"
  "subspace build|$M|$T/img.png|-o|$out/s.subspace|$M"
  "subspace inspect|$S|$S"
  "subspace edit|$T/img.png|--subspace|$S|-o|$out/e.png|$S"
  "subspace suggest|$T/img.png|--subspace|$S|-o|$out/e.png|$S"
  "ocio bake|$C|--out-dir|$out/looks|$C"
  "ocio config|$T/good.cmf|--base|$T/no such.ocio|--out-dir|$out/looks|$T/no such.ocio"
  "ocio apply|$C|$T/img.png|-o|$out/a.png|$C"
  "ocio apply|$T/good.cmf|$M|-o|$out/a.png|$M"
  "wb|$M|--method|grey-world|-o|$out/w.png|$M"
  "wb|$T/img.png|--class|$C|-o|$out/w.png|$C"
  "wb evaluate|--spectra|$T/no such folder|$T/no such folder"
  "render|$T/no such scene.json|-o|$out/r.exr|$T/no such scene.json"
  "scene inspect|$T/no such scene.json|$T/no such scene.json"
  "scene export|$T/no such scene.json|-o|$out/s.obj|$T/no such scene.json"
)
verbs=()
for c in "${missing[@]}"; do
  IFS='|' read -r -a f <<<"$c"
  verb=${f[0]} named=${f[${#f[@]} - 1]} args=("${f[@]:1:${#f[@]}-2}")
  read -r -a words <<<"$verb"
  run 1 "$APPEAR" "${words[@]}" "${args[@]}"
  stderr_has "$named"
  [[ -z "$(ls -A "$out")" ]] || fail "$verb wrote for a missing input: $(ls -A "$out")"
  [[ " ${verbs[*]} " == *" $verb "* ]] || verbs+=("$verb")
done
pass "a missing input exits 1 naming it, in ${#missing[@]} cases over ${#verbs[@]} verbs"

for verb in "${verbs[@]}" "color convert" "color delta-e" version; do
  read -r -a words <<<"$verb"
  run 0 "$APPEAR" "${words[@]}" --help
  stdout_has "Usage: appear ${words[*]}"
  run 2 "$APPEAR" "${words[@]}" --no-such-option
  stderr_has "Run with --help for more information"
  if [[ $verb != version ]]; then
    run 2 "$APPEAR" "${words[@]}"
  fi
done
pass "--help exits 0; no arguments and unknown options exit 2, for every verb"

# Numbers out of range are usage errors with the range in words, not the largest double.
run 2 "$APPEAR" wb "$T/img.png" --method grey-world --jobs 0 -o "$out/w.png"
stderr_has "--jobs: 0 is not allowed: the value must be greater than 0"
run 2 "$APPEAR" wb "$T/img.png" --method grey-world --threads -1 -o "$out/w.png"
stderr_has "--threads: -1 is not allowed: the value must be 0 or more"
run 2 "$APPEAR" stylize "$T/img.png" --class "$T/good.cmf" --segments 100 -o "$out/s.png"
stderr_has "--segments: 100 is not allowed: the value must be from 1 to 64"
run 2 "$APPEAR" diff "$T/img.png" "$T/img.png" --scale 0
stderr_has "--scale: 0 is not allowed: the value must be greater than 0"
if grep -q 1797693 "$T/err"; then fail "a message prints the largest double"; fi
[[ -z "$(ls -A "$out")" ]] || fail "a usage error wrote $(ls -A "$out")"
pass "out-of-range numbers exit 2 with the range in words"
