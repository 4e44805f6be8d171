#pragma once

#include <string>
#include <vector>

#include <appear/manifold/family.h>

namespace appear::files {

// A family index (JSON, format "appear-manifold-family", version 1): the class and, per member,
// its parameter value and .cmf file (relative to the index's folder). docs/cmf.md.
struct FamilyMemberEntry {
    double t = 0;
    std::string file;                 // relative to the index
    std::vector<std::string> inputs;  // what it was built from
};

std::string encodeFamily(const std::string& className,
                         const std::vector<FamilyMemberEntry>& members);
// Reads the index and every member file; throws InputError naming what is wrong.
ManifoldFamily readFamily(const std::string& indexPath,
                          std::vector<FamilyMemberEntry>* entries = nullptr);

}  // namespace appear::files
