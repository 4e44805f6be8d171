# One gtest binary per core component, named after it; every test is labelled "unit".
function(appear_unit_test component)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/*.cpp)
  add_executable(appear_unit_${component} ${_sources})
  target_link_libraries(appear_unit_${component} PRIVATE appear::${component} appear::fixtures
    GTest::gtest GTest::gtest_main appear::build_flags ${ARGN})
  target_include_directories(appear_unit_${component} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  gtest_discover_tests(appear_unit_${component}
    TEST_PREFIX "unit.${component}."
    PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 60)
endfunction()

appear_unit_test(util)
appear_unit_test(image)
appear_unit_test(color)
appear_unit_test(manifold)
appear_unit_test(balance)
appear_unit_test(subspace)
appear_unit_test(scene)
appear_unit_test(render)
appear_unit_test(radiance)
appear_unit_test(files ZLIB::ZLIB zstd::libzstd_shared)
if(APPEAR_WITH_OCIO)
  appear_unit_test(ocio)
  target_link_libraries(appear_unit_ocio PRIVATE appear::ocio_gpu)
endif()
