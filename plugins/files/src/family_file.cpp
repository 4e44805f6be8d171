#include <appear/files/family_file.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <appear/files/cmf_format.h>
#include <appear/files/histogram_file.h>
#include <appear/util/error.h>

namespace appear::files {

std::string encodeFamily(const std::string& className,
                         const std::vector<FamilyMemberEntry>& members) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& m : members) a.push_back({{"t", m.t}, {"file", m.file}, {"inputs", m.inputs}});
    return nlohmann::json({{"format", "appear-manifold-family"},
                           {"version", 1},
                           {"class", className},
                           {"members", a}})
               .dump(2) +
           "\n";
}

ManifoldFamily readFamily(const std::string& path, std::vector<FamilyMemberEntry>* entries) {
    const nlohmann::json j =
        nlohmann::json::parse(readSmallFile(path, size_t(1) << 20), nullptr, false);
    auto fail = [&](const std::string& m) { throw InputError(path + ": " + m); };
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != "appear-manifold-family")
        fail("not a manifold family index (format field)");
    if (j.value("version", 0) != 1) fail("unsupported family version");
    if (!j.contains("members") || !j["members"].is_array() || j["members"].empty())
        fail("no members");
    std::vector<double> ts;
    std::vector<Manifold> ms;
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    for (const auto& m : j["members"]) {
        if (!m.is_object() || !m.contains("t") || !m["t"].is_number() || !m.contains("file") ||
            !m["file"].is_string())
            fail("each member needs a number t and a file");
        FamilyMemberEntry e;
        e.t = m["t"].get<double>();
        e.file = m["file"].get<std::string>();
        if (m.contains("inputs") && m["inputs"].is_array())
            for (const auto& i : m["inputs"])
                if (i.is_string()) e.inputs.push_back(i.get<std::string>());
        ts.push_back(e.t);
        ms.push_back(readCmf((folder / e.file).string()));
        if (entries) entries->push_back(e);
    }
    try {
        return ManifoldFamily(std::move(ts), std::move(ms));
    } catch (const InputError& e) {
        fail(e.what());
    }
    throw InputError(path + ": unreadable");
}

}  // namespace appear::files
