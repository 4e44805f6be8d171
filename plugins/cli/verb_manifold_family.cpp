// appear manifold family | family-at: parametrised families of manifolds (thesis §7.4.1).

#include <filesystem>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/files/cmf_format.h>
#include <appear/files/family_file.h>
#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/manifold/family.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "all_or_nothing.h"
#include "counted.h"
#include "manifold_acquire.h"
#include "manifold_verbs.h"
#include "option_spelling.h"
#include "usage_error.h"

namespace appear::cli {

namespace {

struct FamilyOptions {
    AcquireOptions acquire;
    ReduceOptions reduce;
    std::vector<std::string> members;  // "T:input[,input...]"
    std::string out, picture;
    bool json = false;
};

// "T:INPUT[,INPUT...]" as the member's parameter and its inputs.
std::pair<double, std::vector<std::string>> parseMember(const std::string& spec) {
    const size_t colon = spec.find(':');
    char* end = nullptr;
    const double t =
        colon == std::string::npos ? NAN : std::strtod(spec.substr(0, colon).c_str(), &end);
    if (colon == std::string::npos || !std::isfinite(t) || *end != '\0')
        throw UsageError("--member '" + spec +
                         "': expected T:INPUT[,INPUT...], e.g. 0.25:sunrise.exr");
    std::vector<std::string> inputs;
    const std::string rest = spec.substr(colon + 1);
    for (size_t p = 0; p <= rest.size();) {
        const size_t q = std::min(rest.find(',', p), rest.size());
        if (q > p) inputs.push_back(rest.substr(p, q - p));
        p = q + 1;
    }
    return {t, inputs};
}

struct Members {
    std::vector<files::FamilyMemberEntry> entries;
    std::vector<double> ts;
    std::vector<Manifold> manifolds;
    size_t inputs = 0, skipped = 0;  // over every member
};

// Every member's manifold, built before anything is written.
Members buildMembers(const FamilyOptions& o, const std::filesystem::path& index) {
    Members out;
    for (size_t i = 0; i < o.members.size(); ++i) {
        const auto [t, inputs] = parseMember(o.members[i]);
        AcquireOptions a = o.acquire;
        a.inputs = inputs;
        files::requireNotAnInput(o.out, acquisitionInputs(a.inputs), false);
        const AcquireResult r = acquire(a, false);
        if (const std::string why = whyNoSamples(r); !why.empty())
            throw InputError(fmt::format("member t = {}: {}", t, why));
        out.inputs += r.acquired.size(), out.skipped += r.skipped();
        Manifold m = reduceHistogram(r.file, o.reduce, a.seed, a.threads, false);
        m.info().provenance.push_back(fmt::format("family member t = {}", t));
        files::FamilyMemberEntry e;
        e.t = t;
        e.file = index.stem().string() + "-" + std::to_string(i) + ".cmf";
        e.inputs = r.file.inputs;
        if (!o.json) fmt::print("member t = {}: {} inputs -> {}\n", t, r.file.images, e.file);
        out.entries.push_back(e);
        out.ts.push_back(t);
        out.manifolds.push_back(std::move(m));
    }
    return out;
}

int runFamily(const FamilyOptions& o) {
    const std::filesystem::path index(o.out);
    if (index.extension() != ".json")
        throw InputError(o.out + ": the family index must end in .json");
    if (!o.picture.empty() && !oiio::canWriteFormat(o.picture))
        throw InputError(o.picture + ": no image writer for this extension");
    files::prepareOutputFile(o.out, "-o");
    if (!o.picture.empty()) files::prepareOutputFile(o.picture, "--picture");
    const Members m = buildMembers(o, index);
    const ManifoldFamily family(m.ts, m.manifolds);  // validates before anything is written
    // A failed write removes what this run wrote: a family is complete or absent.
    AllOrNothing written;
    for (size_t i = 0; i < m.entries.size(); ++i)
        written.write((index.parent_path() / m.entries[i].file).string(),
                      [&](const std::string& p) { files::writeCmf(p, m.manifolds[i]); });
    if (!o.picture.empty())
        written.write(o.picture, [&](const std::string& p) {
            oiio::writeImage(p, renderFamily(family, 256, 128));
        });
    written.write(o.out, [&](const std::string& p) {
        files::writeFileAtomic(p, files::encodeFamily(o.reduce.className, m.entries));
    });
    written.commit();
    if (o.json) {
        nlohmann::json members = nlohmann::json::array();
        for (const auto& e : m.entries)
            members.push_back({{"t", e.t}, {"file", e.file}, {"inputs", e.inputs.size()}});
        fmt::print("{}\n", nlohmann::json({{"output", o.out}, {"members", members}}).dump(2));
    } else {
        fmt::print("{}: family of {}\n", o.out, counted(m.entries.size(), "member"));
    }
    return skippedInputs("manifold family", m.skipped, m.inputs);
}

struct AtOptions {
    std::string family, out;
    double t = 0;
};

int runAt(const AtOptions& o) {
    if (std::filesystem::path(o.out).extension() != ".cmf")
        throw InputError(o.out + ": the output must end in .cmf");
    files::requireNotAnInput(o.out, {o.family}, false);
    files::prepareOutputFile(o.out, "-o");
    const ManifoldFamily family = files::readFamily(o.family);
    // Beyond its members a family has nothing to interpolate: refused, not clamped silently.
    const double lo = family.params().front(), hi = family.params().back();
    if (!(o.t >= lo && o.t <= hi))
        throw UsageError(fmt::format("--at {}: outside the family's members, t from {} to {} ({})",
                                     o.t, lo, hi, o.family));
    files::writeCmf(o.out, family.at(o.t));
    fmt::print("{}: the family at t = {}\n", o.out, o.t);
    return 0;
}

}  // namespace

void addManifoldFamilyVerbs(CLI::App& verb, ExitCode& exit) {
    {
        auto o = std::make_shared<FamilyOptions>();
        auto* cmd = verb.add_subcommand(
            "family",
            "Build a family of manifolds, one per parameter value (time of day, season...)");
        cmd->add_option("--member", o->members, "T:INPUT[,INPUT...] (repeat per member)")
            ->required();
        cmd->add_option("-o,--out", o->out, "Family index (.json); members are written beside it")
            ->required();
        refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
        cmd->add_option("--picture", o->picture,
                        "Write the family as a picture (parameter across, manifold down)");
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        addReduceOptions(cmd, o->reduce);
        addAcquireOptions(cmd, o->acquire);
        cmd->footer(
            "Example (sky over a day, from equirectangular environment maps):\n"
            "  appear manifold family --class sky --method mds --mask none --region top \\\n"
            "    --member 0:night.exr --member 0.25:sunrise.exr --member 0.5:courtyard.exr "
            "--member 0.75:sunset.exr \\\n"
            "    -o sky.json --picture sky-family.png");
        cmd->callback([o, &exit] { exit.value = runFamily(*o); });
    }
    {
        auto o = std::make_shared<AtOptions>();
        auto* cmd = verb.add_subcommand("family-at",
                                        "Interpolate a family's manifold at a parameter value");
        cmd->add_option("family", o->family, "Family index (.json)")->required();
        cmd->add_option("--at", o->t,
                        "Parameter value, within the members' range (the first to the last t)")
            ->required();
        cmd->add_option("-o,--out", o->out, "Manifold to write (.cmf)")->required();
        refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
        cmd->footer("Example:\n  appear manifold family-at sky.json --at 0.6 -o sky-afternoon.cmf");
        cmd->callback([o, &exit] { exit.value = runAt(*o); });
    }
}

}  // namespace appear::cli
