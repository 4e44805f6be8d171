#pragma once

#include <string>

namespace appear::cli {

// Escapes text for HTML element content and attribute values.
std::string htmlEscape(const std::string& text);

// The shared page frame of appear's reports: title, a small stylesheet (checkerboard behind
// transparent thumbnails, readable tables), body.
std::string htmlPage(const std::string& title, const std::string& body);

}  // namespace appear::cli
