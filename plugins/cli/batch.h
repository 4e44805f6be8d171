#pragma once

// The batch frame every image verb shares (issue 5, point 6): inputs as files, folders or @lists;
// -o for one input or --out-dir for many; --suffix; --shard i/N for array-job schedulers; --jobs
// images at once; a progress line per image; a bad file (InputError) is reported and skipped,
// while a bug (InvariantError or any other exception) ends the whole run; a summary at the end,
// and exit 1 if any failed; never an input overwritten; --json for a report.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace appear::cli {

struct BatchOptions {
    std::vector<std::string> inputs;
    std::string out, outDir, suffix, shard;
    int jobs = 1, threads = 0;
    bool json = false, keepFolders = false;
    std::vector<std::string> inputExtensions;  // what a folder gives (empty: images)
    std::string unit = "image";                // what an input is, in messages ("scene")
    // Threads for each image's own work: --threads shared among the --jobs (0 = all cores).
    int threadsPerJob() const;
};

// Registers the options above on a verb (inputs positional; required unless the verb has
// subcommands of its own, which a required positional would shadow).
void addBatchOptions(CLI::App* cmd, BatchOptions& o, bool inputsRequired = true);

// What one image's work returns: the output written, the report row's fields and a few words
// for the progress line.
struct BatchResult {
    nlohmann::json row = nlohmann::json::object();
    std::string summary;
};

// `message` prefixed with "input: " unless it already starts with it (messages name the input
// once).
std::string namingTheInput(const std::string& input, const std::string& message);

// Runs `process(input, output)` for every input of this shard, `jobs` at once. The output is -o,
// or --out-dir/[FOLDER/]STEM SUFFIX EXT with EXT `extension` (empty: the input's own) and FOLDER
// the input's own below the inputs' common folder with --keep-folders (batch_outputs.h). Inputs
// that would write one file are refused (UsageError) before any work, and the output folders
// (parents too) are made and proven writable first. Prints
// "<verb>: [k/N] in -> out (summary)" per image to stderr and a summary line, plus with --json a
// report {"images": [...], "failed": [...]} on stdout (`extra` merged into it). Returns the exit
// code. Throws UsageError for a usage problem and InputError for an unwritable output, both
// found before any image is touched.
int runBatch(
    const std::string& verb, const BatchOptions& o, const std::string& extension,
    const std::function<BatchResult(const std::string& input, const std::string& output)>& process,
    const nlohmann::json& extra = nlohmann::json::object());

}  // namespace appear::cli
