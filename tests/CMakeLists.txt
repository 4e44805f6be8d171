# Tests: unit (gtest, mirrors core/), integration (the built tools with the real host tools),
# bench (Google Benchmark + accuracy-vs-time sweeps; only a smoke run is in ctest).
if(APPEAR_WITH_TESTS)
  include(GoogleTest)
  add_subdirectory(unit)
  if(APPEAR_WITH_OIIO)
    add_subdirectory(integration)
  endif()
endif()
if(APPEAR_WITH_BENCH)
  add_subdirectory(bench)
endif()
