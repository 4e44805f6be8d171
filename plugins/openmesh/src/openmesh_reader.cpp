// PLY, OFF and STL through OpenMesh into core's Scene.

#include "openmesh_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

// MeshIO before the kernel headers, as OpenMesh requires.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <appear/util/error.h>

#include "vertex_table.h"

namespace appear::openmesh {
namespace {

struct Traits : OpenMesh::DefaultTraits {
    VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::TexCoord2D);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

// OpenMesh 9's PLY reader dereferences an element that is not there when a header's property
// comes before any element, or an element keyword is misspelt (it crashed under the fuzz
// target): the header's structure is checked first. Only the structure: the values are
// OpenMesh's to read.
void requirePlyHeaderStructure(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    const auto fileBytes = static_cast<long long>(std::filesystem::file_size(path));
    // Every value of an element takes at least one byte (a binary uchar) in the body, so counts
    // beyond the file's size are a damaged header, and OpenMesh would reserve memory for them.
    long long bodyBytes = 0, count = 0, properties = 0;
    const auto closeElement = [&] { bodyBytes += count * std::max(1LL, properties); };
    if (!std::getline(in, line) || line.substr(0, 3) != "ply")
        throw InputError(path + ": not a PLY file (no 'ply' on its first line)");
    bool element = false;
    constexpr size_t kMaxHeaderLines = 4096;
    for (size_t n = 2; std::getline(in, line); ++n) {
        if (n > kMaxHeaderLines) throw InputError(path + ": no end_header in its first 4096 lines");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        for (char c : line)
            if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') ||
                static_cast<unsigned char>(c) >= 0x80)
                throw InputError(path + ": PLY header line " + std::to_string(n) +
                                 ": a byte that is not printable ASCII (a damaged header)");
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "end_header") {
            if (!element) throw InputError(path + ": the PLY header declares no element");
            closeElement();
            if (bodyBytes > fileBytes)
                throw InputError(path + ": the PLY header declares more values than the file " +
                                 "holds (" + std::to_string(fileBytes) + " bytes)");
            return;
        }
        if (keyword == "element") {
            if (element) closeElement();
            std::string name;
            count = -1, properties = 0;
            if (!(words >> name >> count) || count < 0 || count > fileBytes)
                throw InputError(path + ": PLY header line " + std::to_string(n) +
                                 ": an element needs a name and a count the file can hold");
            element = true;
        } else if (keyword == "property") {
            if (!element)
                throw InputError(path + ": PLY header line " + std::to_string(n) +
                                 ": a property before any element");
            // A malformed property line sent OpenMesh's header reader into an endless loop.
            static const std::set<std::string> kTypes = {
                "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
            std::string type, name, countType, itemType;
            words >> type;
            const bool list = type == "list";
            const bool known = list ? bool(words >> countType >> itemType >> name) &&
                                          kTypes.count(countType) && kTypes.count(itemType)
                                    : bool(words >> name) && kTypes.count(type);
            if (!known)
                throw InputError(path + ": PLY header line " + std::to_string(n) +
                                 ": a property needs a known type and a name");
            ++properties;
        } else if (keyword == "format") {
            // A format it cannot parse sent OpenMesh's header reader into an endless loop too.
            std::string kind, version, rest;
            words >> kind >> version;
            if ((kind != "ascii" && kind != "binary_little_endian" &&
                 kind != "binary_big_endian") ||
                version != "1.0" || (words >> rest))
                throw InputError(path + ": PLY header line " + std::to_string(n) +
                                 ": the format must be ascii, binary_little_endian or "
                                 "binary_big_endian 1.0");
        } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
            throw InputError(path + ": PLY header line " + std::to_string(n) + ": unknown '" +
                             keyword.substr(0, 40) + "'");
        }
    }
    throw InputError(path + ": the PLY header has no end_header");
}

// OpenMesh reserves memory for the counts an OFF or binary STL header declares before it reads
// a value: a damaged header asked for 41 GB under the fuzz target. The counts are checked against
// the file's size first (each vertex and face takes at least a few bytes); OFF is read as text
// (the binary variant is refused).
void requireOffCounts(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const auto fileBytes = static_cast<long long>(std::filesystem::file_size(path));
    // The header as OpenMesh reads it: the magic alone on the first line, the counts on the next
    // line that is not a comment; printable ASCII only. (OpenMesh 9 skips the rest of the magic's
    // line: "OFF 3 1 0" had it take the first vertex for the counts, and a damaged one there hid
    // a count of 10^80 from this check.)
    const auto words = [&](const std::string& line) {
        for (char c : line)
            if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') ||
                static_cast<unsigned char>(c) >= 0x80)
                throw InputError(path +
                                 ": the OFF header has a byte that is not printable "
                                 "ASCII (a damaged or binary header)");
        std::vector<std::string> w;
        std::istringstream s(line);
        for (std::string x; s >> x;) w.push_back(x);
        return w;
    };
    std::string line;
    std::getline(in, line);
    std::vector<std::string> first = words(line);
    const std::string magic = first.empty() ? "" : first[0];
    const size_t off = magic.rfind("OFF");
    if (off == std::string::npos || off + 3 != magic.size() ||
        magic.find_first_not_of("STCN4n") < off)
        throw InputError(path + ": not an OFF file (its first word is not OFF, COFF, NOFF, ...)");
    if (first.size() > 1 && first[1] == "BINARY")
        throw InputError(path + ": binary OFF files are not read");
    if (first.size() > 1)
        throw InputError(path + ": '" + line.substr(0, 40) +
                         "': the counts are on the OFF line, where OpenMesh's reader does not "
                         "look: put them on the next line");
    std::vector<std::string> counts;
    while (counts.empty() && std::getline(in, line)) {
        std::vector<std::string> w = words(line);
        if (!w.empty() && w[0][0] != '#') counts = w;
    }
    if (!counts.empty() && counts[0] == "BINARY")
        throw InputError(path + ": binary OFF files are not read");
    std::vector<long long> n;
    for (const std::string& c : counts) {
        size_t used = 0;
        long long v = -1;
        try {
            v = std::stoll(c, &used);
        } catch (const std::exception&) {
        }
        if (used != c.size() || v < 0 || v > fileBytes)
            throw InputError(path +
                             ": the OFF header's counts are not counts the file can hold ('" +
                             c.substr(0, 20) + "')");
        n.push_back(v);
    }
    // "0 0 0\n" is the shortest vertex, "3 0 1 2\n" the shortest face.
    if (n.size() < 2 || n[0] * 6 + n[1] * 8 > fileBytes + 16)
        throw InputError(path +
                         ": the OFF header declares more vertices and faces than the file "
                         "holds (" +
                         std::to_string(fileBytes) + " bytes)");
    // The body is numbers: a word that is not one (a damaged file) left OpenMesh's text reader
    // failing in a loop that took all memory. Only a lexical check: the values are OpenMesh's.
    for (size_t lineNo = 2; std::getline(in, line); ++lineNo)
        for (const std::string& w : words(line)) {
            if (w[0] == '#') break;
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (end != w.c_str() + w.size() || !std::isfinite(v))
                throw InputError(path + ": line " + std::to_string(lineNo) + ": '" +
                                 w.substr(0, 20) + "' is not a finite number");
        }
}

void requireStlCount(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const auto fileBytes = static_cast<long long>(std::filesystem::file_size(path));
    char head[84] = {};
    in.read(head, 84);
    if (std::string(head, 5) == "solid" || in.gcount() < 84) return;  // text STL, or too short
    uint32_t faces = 0;
    std::memcpy(&faces, head + 80, 4);  // little-endian, as the format says
    if (84 + 50LL * faces > fileBytes)
        throw InputError(path + ": the binary STL header declares " + std::to_string(faces) +
                         " triangles, more than the file holds");
}

}  // namespace

LoadedScene readOpenMesh(const std::string& path, const std::string& format) {
    if (format == "ply") requirePlyHeaderStructure(path);
    if (format == "off") requireOffCounts(path);
    if (format == "stl") requireStlCount(path);
    Mesh mesh;
    OpenMesh::IO::Options options =
        OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
    // OpenMesh prints its own complaints to std::cerr and reports only failure.
    if (!OpenMesh::IO::read_mesh(mesh, path, options))
        throw InputError(path + ": cannot be read as " + format +
                         " (missing, unreadable, or not a " + format + " file)");
    LoadedScene loaded;
    loaded.format = format;
    Scene& scene = loaded.scene;
    scene.objects.push_back({std::filesystem::path(path).stem().string()});
    Material m;
    m.name = "default";
    scene.materials.push_back(m);
    const bool normals = options.check(OpenMesh::IO::Options::VertexNormal);
    const bool uvs = options.check(OpenMesh::IO::Options::VertexTexCoord);
    VertexTable vertices(scene.mesh, normals, uvs);
    for (const auto& face : mesh.faces()) {
        glm::uvec3 triangle;
        int k = 0;
        for (const auto& v : face.vertices()) {
            if (k == 3) break;  // a TriMesh's faces are triangles
            const auto& p = mesh.point(v);
            const auto& n = mesh.normal(v);
            const auto& t = mesh.texcoord2D(v);
            triangle[k++] = vertices.add({v.idx(), v.idx(), v.idx()}, p.data(), n.data(), t.data());
        }
        scene.mesh.triangles.push_back(triangle);
        scene.mesh.objectIds.push_back(0);
        scene.mesh.materialIds.push_back(0);
    }
    return loaded;
}

}  // namespace appear::openmesh
