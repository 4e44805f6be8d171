// appear subspace build | inspect | edit | suggest: shape and colour subspaces of an image class
// (thesis ch. 6), one file per subcommand.

#include "subspace_verbs.h"
#include "verbs.h"

namespace appear::cli {

void addSubspaceVerb(CLI::App& app, ExitCode& exit) {
    auto* verb = app.add_subcommand(
        "subspace", "Shape and colour subspaces of an image class (build, inspect, edit, suggest)");
    verb->require_subcommand(1);
    addSubspaceBuild(verb, exit);
    addSubspaceEdit(verb, exit);
    addSubspaceSuggest(verb, exit);
    addSubspaceInspect(verb, exit);
}

}  // namespace appear::cli
