// Demo section: the real sample data, with thumbnails, source package and licence.

#include <algorithm>
#include <filesystem>
#include <map>

#include <fmt/core.h>

#include <appear/image/resize.h>
#include <appear/image/tonemap.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "demo_sections.h"
#include "html_report.h"
#include "text_output.h"

namespace appear::cli {

namespace fs = std::filesystem;

namespace {

bool isImageKind(const std::string& kind) {
    return kind == "photo" || kind == "photo-rgba" || kind == "hdr-environment";
}

// Writes a PNG thumbnail (longest side 160 px) and returns its path relative to the report.
std::string writeThumbnail(const SampleFile& f, DemoContext& ctx) {
    const oiio::LoadedImage img = oiio::readImage(f.path);
    const int longest = std::max(img.image.width(), img.image.height());
    const double s = std::min(1.0, 160.0 / longest);
    Image thumb = resize(img.image, std::max(1, int(img.image.width() * s + 0.5)),
                         std::max(1, int(img.image.height() * s + 0.5)), ctx.threads);
    if (f.kind == "hdr-environment") reinhardTonemap(thumb, 0.18, ctx.threads);
    const std::string rel =
        "thumbs/" + f.package + "/" + fs::path(f.relative).stem().string() + ".png";
    makeOutputFolder(ctx.outDir + "/thumbs/" + f.package);
    oiio::writeImage(ctx.outDir + "/" + rel, thumb);
    return rel;
}

}  // namespace

std::string samplesSection(DemoContext& ctx) {
    std::string html = "<h2>Sample data</h2>\n";
    if (!ctx.samples) {
        html += "<p class=\"fail\">Samples not fetched: no manifest in <code>" +
                htmlEscape(ctx.samplesFolder) +
                "</code>. Run <code>scripts/fetch-samples</code>.</p>\n";
        ctx.report["samples"] = {{"fetched", false}};
        return html;
    }
    std::map<std::string, std::vector<const SampleFile*>> byPackage;
    for (const SampleFile& f : ctx.samples->files) byPackage[f.package].push_back(&f);
    html +=
        "<p>Real data from Debian packages, fetched by <code>scripts/fetch-samples</code> into "
        "<code>" +
        htmlEscape(ctx.samples->root) +
        "</code> (never committed). Checksums are in its manifest.json.</p>\n"
        "<table><tr><th class=l>package</th><th class=l>version</th><th class=l>licence</th>"
        "<th class=l>kind</th><th>files</th><th>MB</th></tr>\n";
    size_t todo = 0;
    for (auto& [pkg, files] : byPackage)
        if (isImageKind(files.front()->kind))
            todo += std::min<size_t>(files.size(), size_t(ctx.thumbsPerPackage));
    ProgressCounter progress(ctx.progress, "sample thumbnails", int64_t(std::max<size_t>(todo, 1)));
    std::string galleries;
    nlohmann::json packages = nlohmann::json::array();
    for (auto& [pkg, files] : byPackage) {
        const SampleFile& first = *files.front();
        long long bytes = 0;
        for (const SampleFile* f : files) bytes += f->bytes;
        std::string licence = htmlEscape(first.licence);
        if (!first.copyright.empty()) {
            makeOutputFolder(ctx.outDir + "/licences");
            const std::string dst = "licences/" + pkg + ".txt";
            fs::copy_file(ctx.samples->root + "/" + first.copyright, ctx.outDir + "/" + dst,
                          fs::copy_options::overwrite_existing);
            licence = "<a href=\"" + dst + "\">" + licence + "</a>";
        }
        html += fmt::format(
            "<tr><td class=l>{}</td><td class=l>{}</td><td class=l>{}</td><td class=l>{}</td>"
            "<td>{}</td><td>{:.1f}</td></tr>\n",
            htmlEscape(pkg), htmlEscape(first.version), licence, htmlEscape(first.kind),
            files.size(), double(bytes) / 1e6);
        packages.push_back({{"package", pkg},
                            {"version", first.version},
                            {"licence", first.licence},
                            {"files", files.size()},
                            {"bytes", bytes}});
        if (!isImageKind(first.kind)) continue;
        galleries += "<h3>" + htmlEscape(pkg) + "</h3>\n<div class=thumbs>\n";
        int shown = 0;
        for (const SampleFile* f : files) {
            if (shown >= ctx.thumbsPerPackage) break;
            try {
                const std::string rel = writeThumbnail(*f, ctx);
                galleries += "<figure><img src=\"" + htmlEscape(rel) + "\" alt=\"\"><figcaption>" +
                             htmlEscape(fs::path(f->relative).filename().string()) +
                             "</figcaption></figure>\n";
            } catch (const InputError& e) {
                galleries += "<figure class=fail>" + htmlEscape(e.what()) + "</figure>\n";
            }
            ++shown;
            progress.add();
        }
        galleries += "</div>\n";
    }
    progress.finish();
    html += "</table>\n" + galleries;
    ctx.report["samples"] = {
        {"fetched", true}, {"root", ctx.samples->root}, {"packages", packages}};
    return html;
}

}  // namespace appear::cli
