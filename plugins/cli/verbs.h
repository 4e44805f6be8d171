#pragma once

// Every verb registers itself on the top-level app; its callback runs the verb and stores the
// exit code (0 ok, 1 failure; usage errors are CLI11's and exit 2).

#include <CLI/CLI.hpp>

namespace appear::cli {

struct ExitCode {
    int value = 0;
};

void addVersionVerb(CLI::App& app, ExitCode& exit);
void addColorVerb(CLI::App& app, ExitCode& exit);
void addDiffVerb(CLI::App& app, ExitCode& exit);
void addManifoldVerb(CLI::App& app, ExitCode& exit);
void addCompressVerbs(CLI::App& app, ExitCode& exit);  // compress, decompress
void addRecolourVerbs(CLI::App& app, ExitCode& exit);  // suggest, stylize
void addSubspaceVerb(CLI::App& app, ExitCode& exit);   // subspace build, inspect
void addOcioVerb(CLI::App& app, ExitCode& exit);       // only with OpenColorIO
void addWbVerb(CLI::App& app, ExitCode& exit);         // only with OpenColorIO (writes CLF)
void addRenderVerb(CLI::App& app, ExitCode& exit);     // only with the mesh plugin (OpenMesh)
void addSceneVerb(CLI::App& app, ExitCode& exit);      // scene inspect, export (mesh plugin)

}  // namespace appear::cli
