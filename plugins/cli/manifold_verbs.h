#pragma once

#include <CLI/CLI.hpp>

#include "verbs.h"

namespace appear::cli {

// inspect and palette (verb_manifold_view.cpp), registered under `appear manifold`.
void addManifoldViewVerbs(CLI::App& manifold, ExitCode& exit);

}  // namespace appear::cli
