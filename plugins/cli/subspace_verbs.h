#pragma once

// The subcommands of `appear subspace`, each in its own file (verb_subspace_*.cpp).

#include <CLI/CLI.hpp>

#include "verbs.h"

namespace appear::cli {

void addSubspaceBuild(CLI::App* verb, ExitCode& exit);
void addSubspaceInspect(CLI::App* verb, ExitCode& exit);
void addSubspaceEdit(CLI::App* verb, ExitCode& exit);
void addSubspaceSuggest(CLI::App* verb, ExitCode& exit);
void addSubspaceEvaluate(CLI::App* verb, ExitCode& exit);

}  // namespace appear::cli
