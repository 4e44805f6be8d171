// appear demo: runs the showcase on the samples and writes an HTML report.

#include <filesystem>

#include <fmt/core.h>

#include <appear/files/atomic_file.h>
#include <appear/util/build_info.h>

#include "demo_sections.h"
#include "html_report.h"
#include "progress_bar.h"
#include "text_output.h"
#include "verbs.h"

namespace appear::cli {

namespace {

struct DemoOptions {
    std::string out = "report", samples, bench;
    int threads = 0;
    int thumbs = 12;
};

int runDemo(const DemoOptions& o) {
    DemoContext ctx;
    ctx.outDir = o.out;
    ctx.samplesFolder = o.samples.empty() ? defaultSamplesFolder() : o.samples;
    ctx.samples = readSampleManifest(ctx.samplesFolder);
    ctx.benchDir = o.bench;
    ctx.threads = o.threads;
    ctx.thumbsPerPackage = o.thumbs;
    ctx.progress = terminalProgress();
    makeOutputFolder(ctx.outDir);

    std::string body =
        "<h1>appear demo report</h1>\n<p>appear " + htmlEscape(appearVersion()) +
        ": data-driven appearance editing. Each capability adds its section here.</p>\n";
    body += colorChecksSection(ctx);
    body += deltaEExampleSection(ctx);
    body += manifoldSection(ctx);
#ifdef APPEAR_HAVE_OCIO
    body += ocioSection(ctx);
    body += balanceSection(ctx);
#endif
    body += subspaceSection(ctx);
    body += benchSection(ctx);
    body += samplesSection(ctx);

    ctx.report["appear"] = appearVersion();
    files::writeFileAtomic(ctx.outDir + "/report.json", ctx.report.dump(2) + "\n");
    const std::string index = ctx.outDir + "/index.html";
    files::writeFileAtomic(index, htmlPage("appear demo report", body));
    fmt::print("report: {}\n", std::filesystem::absolute(index).lexically_normal().string());
    return 0;
}

}  // namespace

void addDemoVerb(CLI::App& app, ExitCode& exit) {
    auto* cmd =
        app.add_subcommand("demo", "Run the showcase on the samples and write an HTML report");
    auto o = std::make_shared<DemoOptions>();
    cmd->add_option("-o,--out", o->out, "Report folder (created; index.html inside)")
        ->capture_default_str();
    cmd->add_option(
        "--samples", o->samples,
        "Samples folder with manifest.json (default $APPEAR_SAMPLES or ~/.cache/appear/samples)");
    cmd->add_option("--bench", o->bench, "Folder of sweep results (CSV + PNG) to include");
    cmd->add_option("--thumbs", o->thumbs, "Thumbnails shown per sample package")
        ->check(CLI::Range(0, 1000))
        ->capture_default_str();
    cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->footer(
        "Examples:\n  appear demo --out report/\n"
        "  appear demo --out /tmp/r --samples ~/.cache/appear/samples --bench build/bench-report");
    cmd->callback([o, &exit] { exit.value = runDemo(*o); });
}

}  // namespace appear::cli
