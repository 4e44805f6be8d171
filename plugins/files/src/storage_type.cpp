#include <appear/files/storage_type.h>

namespace appear::files {

std::string writtenStorage(const std::string& t) {
    if (t == "uint8" || t == "int8") return "uint8";
    if (t == "uint16" || t == "int16" || t == "uint32" || t == "int32") return "uint16";
    if (t == "half") return "half";
    if (t == "float" || t == "double") return "float";
    return "";
}

}  // namespace appear::files
