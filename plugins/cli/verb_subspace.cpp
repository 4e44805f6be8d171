// appear subspace build | inspect | edit | suggest: shape and colour subspaces of an image class
// (thesis ch. 6), one file per subcommand.

#include "subspace_verbs.h"
#include "verbs.h"

namespace appear::cli {

void addSubspaceVerb(CLI::App& app, ExitCode& exit) {
    auto* verb = app.add_subcommand(
        "subspace", "Shape and colour subspaces of an image class (build, inspect, edit, suggest)");
    verb->require_subcommand(1);
    verb->footer(
        "Examples:\n  appear subspace build fish/ -o fish.subspace --sheet fish-aligned.png\n"
        "  appear subspace inspect fish.subspace --out-dir fish-inspect/\n"
        "  appear subspace edit fish.png --subspace fish.subspace --strokes red.json -o red.png\n"
        "  appear subspace suggest fish.png --subspace fish.subspace -o fish-ideas.png\n"
        "Run `appear subspace VERB --help` for a verb's options.");
    addSubspaceBuild(verb, exit);
    addSubspaceEdit(verb, exit);
    addSubspaceSuggest(verb, exit);
    addSubspaceEvaluate(verb, exit);
    addSubspaceInspect(verb, exit);
}

}  // namespace appear::cli
