# One place for compiler flags every appear target shares: warnings, -Werror in CI, sanitizers.
add_library(appear_build_flags INTERFACE)
add_library(appear::build_flags ALIAS appear_build_flags)
target_compile_options(appear_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wconversion -Wno-sign-conversion
  -Wformat=2 -Wimplicit-fallthrough
  # GCC 12 reports false -Wrestrict positives inside libstdc++ for "literal" + std::string (PR 105329).
  -Wno-restrict)
# Shared libraries built with -fPIC may otherwise not inline or call directly their own exported
# functions (ELF lets another library interpose them); appear never relies on interposition.
target_compile_options(appear_build_flags INTERFACE -fno-semantic-interposition)
if(APPEAR_WERROR)
  target_compile_options(appear_build_flags INTERFACE -Werror)
endif()
if(APPEAR_SANITIZE)
  set(_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_compile_options(appear_build_flags INTERFACE ${_san})
  target_link_options(appear_build_flags INTERFACE ${_san})
endif()
