# libFuzzer targets over the file readers (scripts/fuzz builds and runs them with Clang).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "APPEAR_FUZZ needs Clang (CXX=clang++): libFuzzer is Clang's")
endif()
add_executable(appear_fuzz_readers fuzz_readers.cpp)
target_compile_options(appear_fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(appear_fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(appear_fuzz_readers PRIVATE appear::files appear::build_flags)
