# libFuzzer targets over the file readers (scripts/fuzz builds and runs them with Clang).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "APPEAR_FUZZ needs Clang (CXX=clang++): libFuzzer is Clang's")
endif()
add_executable(appear_fuzz_readers fuzz_readers.cpp)
target_compile_options(appear_fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(appear_fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(appear_fuzz_readers PRIVATE appear::files appear::build_flags)

# The scene readers (plugins/openmesh), where the mesh plugin is built (scripts/fuzz --scenes).
if(APPEAR_WITH_OPENMESH)
  add_executable(appear_fuzz_scenes fuzz_scenes.cpp)
  target_compile_options(appear_fuzz_scenes PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(appear_fuzz_scenes PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(appear_fuzz_scenes PRIVATE appear::openmesh appear::render appear::scene
    appear::build_flags)
endif()
