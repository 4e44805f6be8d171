#include "option_spelling.h"

#include <memory>

namespace appear::cli {

void refuseOption(CLI::App* cmd, const std::string& names, const std::string& hint) {
    // The value is never used; the validator, which owns it, refuses any value with the hint.
    auto sink = std::make_shared<std::string>();
    cmd->add_option(names, *sink, "Refused: " + hint)
        ->check(CLI::Validator([sink, hint](std::string&) { return hint; }, "", "refused"))
        ->group("");
}

}  // namespace appear::cli
