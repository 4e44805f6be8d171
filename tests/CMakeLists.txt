# Tests: unit (gtest, mirrors core/), integration (the built tools with the real host tools),
# bench (Google Benchmark + accuracy-vs-time sweeps; only a smoke run is in ctest); fixtures
# (reference data and known-answer generators) for all three.
if(APPEAR_WITH_TESTS OR APPEAR_WITH_BENCH)
  add_subdirectory(fixtures)
endif()
if(APPEAR_WITH_TESTS)
  include(GoogleTest)
  add_subdirectory(unit)
  if(APPEAR_WITH_OIIO)
    add_subdirectory(integration)
    if(APPEAR_WITH_OPENMESH)
      add_subdirectory(external)
    endif()
  endif()
endif()
if(APPEAR_WITH_BENCH)
  add_subdirectory(bench)
endif()

# Slow: libFuzzer over the file readers for a bounded minute (scripts/test --slow).
if(APPEAR_WITH_TESTS)
  find_program(CLANGXX clang++)
  if(CLANGXX)
    add_test(NAME slow.fuzz.readers COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz 60)
    set_tests_properties(slow.fuzz.readers PROPERTIES LABELS slow TIMEOUT 1800
      ENVIRONMENT "APPEAR_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz")
  endif()
endif()
