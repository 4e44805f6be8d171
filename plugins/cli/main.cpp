// appear: data-driven appearance editing from the command line. See `appear --help`.

#include <cstdio>
#include <exception>
#include <new>

#include <fmt/core.h>

#include <appear/util/build_info.h>
#include <appear/util/error.h>

#include "progress_bar.h"
#include "usage_error.h"
#include "verbs.h"

int main(int argc, char** argv) {
    using appear::cli::ExitCode;
    CLI::App app{
        "appear: data-driven appearance editing of images (colour manifolds: OpenColorIO looks, "
        "white balance, compression, recolouring; shape and colour subspaces).\n"
        "Run `appear VERB --help` for a verb's options and examples.",
        "appear"};
    app.set_version_flag("--version", appear::appearVersion());
    // Anywhere on the line (`appear wb ... --quiet`): verbs take their parent's options.
    app.fallthrough();
    app.add_flag_callback(
           "-q,--quiet", [] { appear::cli::setQuietProgress(true); },
           "No progress bars (drawn only when stdout and stderr are terminals) and no per-image "
           "lines; failures and summaries stay")
        ->trigger_on_parse();
    app.require_subcommand(1);
    app.footer(
        "Examples:\n"
        "  appear version\n"
        "  appear color delta-e --lab 50 2.6772 -79.7751 50 0 -82.7485\n"
        "  appear diff before.png after.png -o delta.exr --json\n"
        "  appear manifold build fruit/ --class fruit --dim 1 -o fruit.cmf\n"
        "  appear ocio bake fruit.cmf --strength 0.7 --out-dir looks/\n"
        "Exit codes: 0 ok, 1 failure (bad input, unwritable output), 2 usage error, 3 internal\n"
        "error (a bug in appear).\n"
        "Pixels: NaN or infinite values make an image bad input in every verb (nothing NaN is\n"
        "ever written); HDR and negative values pass through (docs/ocio.md for baked LUTs).");
    ExitCode exit;
    addVersionVerb(app, exit);
    addColorVerb(app, exit);
    addDiffVerb(app, exit);
    addManifoldVerb(app, exit);
    addCompressVerbs(app, exit);
    addRecolourVerbs(app, exit);
    addSubspaceVerb(app, exit);
#ifdef APPEAR_HAVE_OCIO
    addOcioVerb(app, exit);
    addWbVerb(app, exit);
#endif
#ifdef APPEAR_HAVE_OPENMESH
    addRenderVerb(app, exit);
    addSceneVerb(app, exit);
#endif
    // The report left the shipped command: say where it went instead of "unexpected argument".
    app.add_subcommand("demo")->group("")->allow_extras()->fallthrough(false)->callback([&exit] {
        std::fprintf(stderr,
                     "appear demo: the report is no longer part of appear: run scripts/report in "
                     "the source tree (scripts/demo sets up, builds and runs it)\n");
        exit.value = 2;
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const appear::cli::UsageError& e) {
        fmt::print(stderr, "appear: {}\n", e.what());
        return 2;
    } catch (const appear::InputError& e) {
        fmt::print(stderr, "appear: {}\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "appear: out of memory\n");
        return 1;
    } catch (const std::exception& e) {
        // A broken invariant or an unexpected exception is a bug in appear, never bad input.
        fmt::print(stderr,
                   "appear: internal error (a bug in appear, please report it with the command "
                   "line): {}\n",
                   e.what());
        return 3;
    }
    return exit.value;
}
