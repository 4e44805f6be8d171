#pragma once

// Per-channel storage as appear writes it: one of four types, from any type name OpenImageIO
// reports ("uint8", "int16", "half", "double"...), so an output can keep its input's storage.

#include <string>

namespace appear::files {

// "uint8", "uint16", "half" or "float": int8 as uint8, int16 and the 32-bit integers as uint16,
// double as float; "" for an empty or unknown name.
std::string writtenStorage(const std::string& storedType);

}  // namespace appear::files
