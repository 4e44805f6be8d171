#include "batch.h"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <new>
#include <numeric>
#include <set>

#include <fmt/core.h>

#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/timer.h>

#include "batch_outputs.h"
#include "counted.h"
#include "input_list.h"
#include "progress_bar.h"
#include "usage_error.h"
#include "validators.h"

namespace appear::cli {

namespace fs = std::filesystem;

std::string namingTheInput(const std::string& input, const std::string& message) {
    if (message.compare(0, input.size() + 1, input + ":") == 0) return message;
    return input + ": " + message;
}

int BatchOptions::threadsPerJob() const {
    const int j = std::max(1, jobs);
    return threads == 0 ? 0 : std::max(1, threads / j);
}

void addBatchOptions(CLI::App* cmd, BatchOptions& o, bool inputsRequired) {
    auto* inputs = cmd->add_option(
        "inputs", o.inputs,
        "Images, folders or @lists (an image with NaN or infinite pixels fails, the batch goes "
        "on; values beyond 0..1 are kept)");
    if (inputsRequired) inputs->required();
    cmd->add_option("-o,--out", o.out, "Output file (one input)");
    cmd->add_option("--out-dir", o.outDir, "Output folder (same names)");
    cmd->add_option("--suffix", o.suffix, "Added to output names in --out-dir");
    cmd->add_flag("--keep-folders", o.keepFolders,
                  "Under --out-dir, keep each input's folder (below the inputs' common folder), "
                  "so same-named inputs from different folders stay apart");
    cmd->add_option("--shard", o.shard,
                    "Process only shard i/N of the inputs (array jobs: 0/4 .. 3/4)");
    cmd->add_option("--jobs", o.jobs, "Images processed at once")
        ->check(positive())
        ->capture_default_str();
    cmd->add_option("--threads", o.threads, "Threads (0 = all cores)")->check(nonNegative());
    cmd->add_flag("--json", o.json, "Print a JSON report on stdout");
}

int runBatch(const std::string& verb, const BatchOptions& o, const std::string& extension,
             const std::function<BatchResult(const std::string&, const std::string&)>& process,
             const nlohmann::json& extra) {
    if (o.inputs.empty()) throw UsageError("no input " + o.unit + "s given");
    if (o.out.empty() == o.outDir.empty())
        throw UsageError("give either -o FILE (one input) or --out-dir DIR");
    const std::vector<std::string> all = expandInputs(o.inputs, o.inputExtensions);
    if (!o.out.empty() && all.size() != 1)
        throw UsageError("-o takes one input (" + std::to_string(all.size()) +
                         " given); use --out-dir for several");
    // Every input's output, for the whole list: collisions are refused across shards too.
    const std::vector<std::string> names =
        outputPaths(all, {o.out, o.outDir, o.suffix, extension, o.keepFolders});
    std::vector<size_t> mine(all.size());
    std::iota(mine.begin(), mine.end(), size_t(0));
    if (!o.shard.empty()) mine = shardIndices(all.size(), parseShard(o.shard));
    // The folders are made and proven writable before the first image is read.
    std::set<std::string> folders;
    for (size_t i : mine) folders.insert(fs::path(names[i]).parent_path().string());
    for (const std::string& f : folders)
        files::prepareOutputFolder(f, o.out.empty() ? "--out-dir " + o.outDir : "-o " + o.out);
    std::vector<std::string> inputs, outputs;
    for (size_t i : mine) inputs.push_back(all[i]), outputs.push_back(names[i]);
    std::mutex mutex;
    std::vector<std::string> failures;
    nlohmann::json report = nlohmann::json::array();
    std::atomic<int> done{0};
    const Timer timer;
    parallelFor(
        0, int64_t(inputs.size()),
        [&](int64_t k) {
            const std::string& in = inputs[size_t(k)];
            const std::string& out = outputs[size_t(k)];
            try {
                files::requireNotAnInput(out, all, false);
                BatchResult r = process(in, out);
                r.row["input"] = in, r.row["output"] = out;
                const int n = ++done;
                std::lock_guard lock(mutex);
                report.push_back(r.row);
                // --quiet: only failures and the summary. Else the time left at the rate so far.
                if (!quietProgress()) {
                    const size_t rest = inputs.size() - size_t(n);
                    const std::string left =
                        rest > 0 ? fmt::format(", about {} left",
                                               clockTime(timer.seconds() * double(rest) / n))
                                 : "";
                    fmt::print(stderr, "{}: [{}/{}] {} -> {}{}{}\n", verb, n, inputs.size(), in,
                               out, r.summary.empty() ? "" : " (" + r.summary + ")", left);
                }
            } catch (const InputError& e) {
                // Only bad input skips an image; a broken invariant (InvariantError) or any
                // other exception is a bug and stops the whole batch through main's handler.
                std::lock_guard lock(mutex);
                failures.push_back(namingTheInput(in, e.what()));
                fmt::print(stderr, "{}: {}\n", verb, failures.back());
            } catch (const std::bad_alloc&) {
                std::lock_guard lock(mutex);
                failures.push_back(in + ": out of memory (try fewer --jobs)");
                fmt::print(stderr, "{}: {}\n", verb, failures.back());
            }
        },
        std::max(1, o.jobs));
    if (o.json) {
        nlohmann::json j = extra;
        j["images"] = report, j["failed"] = failures;
        fmt::print("{}\n", j.dump(2));
    }
    fmt::print(o.json ? stderr : stdout, "{}: {} of {} done, {} failed\n", verb,
               inputs.size() - failures.size(), counted(inputs.size(), o.unit), failures.size());
    return failures.empty() ? 0 : 1;
}

}  // namespace appear::cli
