# Documentation that works when pasted (issue 15, point 8): every command of README.md and
# docs/*.md (fenced shell lines and the README's verb-table examples) runs on the samples in one
# sandbox and exits 0; tagged commands (an opt-in tier) are skipped and counted with the reason.
source "$(dirname "$0")/lib.sh"
: "${APPEAR_SOURCE:?}"
need_sample apple_red.png >/dev/null
mkdir "$T/work"
run 0 python3 "$APPEAR_SOURCE/tests/docs/run_doc_commands.py" --appear "$APPEAR" \
  --samples "$APPEAR_SAMPLES" --work "$T/work" --source "$APPEAR_SOURCE"
summary=$(grep "^doc commands:" "$T/out") || fail "no summary: $(tail -5 "$T/out")"
ran=$(sed -E 's/^doc commands: ([0-9]+) run.*/\1/' <<<"$summary")
(( ran >= 20 )) || fail "only $ran commands found: $summary"
[[ $summary == *"0 failed"* ]] || fail "$summary"
[[ $summary == *"2 need tier 'setup'"* ]] || fail "the quick start is not tagged: $summary"
[[ $summary == *"6 need tier 'install'"* ]] || fail "the install commands of docs/install.md are not all tagged: $summary"
grep -q "^ok: docs/ocio.md: OCIO=looks/config.ocio ocioconvert" "$T/out" \
  || fail "the documented ocioconvert did not run: $(cat "$T/out")"
pass "$summary"

# The runner itself: a failing command fails it, and a tagged one is skipped.
mkdir -p "$T/fake/docs" "$T/w2"
printf '# x\n\n```sh\nappear diff nosuch.png other.png\n```\n\n```sh tier=slurm\nsbatch job.sh\n```\n' \
  >"$T/fake/README.md"
run 1 python3 "$APPEAR_SOURCE/tests/docs/run_doc_commands.py" --appear "$APPEAR" \
  --samples "$APPEAR_SAMPLES" --work "$T/w2" --source "$T/fake"
stdout_has "doc commands: 1 run, 0 passed, 1 failed, 1 skipped (1 need tier 'slurm')"
pass "a failing documented command fails the run; tiers are honoured"
