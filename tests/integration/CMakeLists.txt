# Integration tests: the built `appear` and the real OpenImageIO tools (oiiotool, iinfo, idiff)
# on real files. Scripts exit 77 to skip (missing sample data, no permission to mount), which
# ctest reports as skipped, never as passed.
find_program(OIIOTOOL oiiotool REQUIRED)
find_program(IINFO iinfo REQUIRED)
find_program(IDIFF idiff REQUIRED)

# The image filters' outputs on fixed inputs, for golden_test.sh.
add_executable(appear_golden_filters golden_filters.cpp)
target_include_directories(appear_golden_filters PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/support)
target_link_libraries(appear_golden_filters PRIVATE appear::oiio appear::fixtures
  OpenImageIO::OpenImageIO appear::build_flags)

set(_env "APPEAR=$<TARGET_FILE:appear>" "APPEAR_GOLDEN_FILTERS=$<TARGET_FILE:appear_golden_filters>" "APPEAR_SAMPLES=${APPEAR_SAMPLES_DIR}"
         "APPEAR_SOURCE=${PROJECT_SOURCE_DIR}" "APPEAR_BUILD=${CMAKE_BINARY_DIR}"
         "APPEAR_OIIO_PLUGINS=$<TARGET_FILE_DIR:cmf_imageio>")
file(GLOB _scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh)
foreach(_script ${_scripts})
  get_filename_component(_name ${_script} NAME_WE)
  add_test(NAME integration.${_name} COMMAND bash ${_script})
  set_tests_properties(integration.${_name} PROPERTIES LABELS integration
    ENVIRONMENT "${_env}" SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
# The report runs every verb on the samples: its quick mode takes ~1.5 min on an idle 2-core
# machine, so a loaded one has room.
set_tests_properties(integration.report_test PROPERTIES TIMEOUT 900)
# Every documented command, the README's leave-one-out `subspace evaluate` among them (about
# 100 s on the 2-core VM: each colour edit is checked against its strokes, docs/subspace.md).
set_tests_properties(integration.doc_commands_test PROPERTIES TIMEOUT 600)
# The .deb tier: debootstrap, apt and a compiler in a chroot (opt-in: scripts/test --deb).
set_tests_properties(integration.deb_chroot_test PROPERTIES LABELS "integration;deb" TIMEOUT 1800)

add_executable(appear_integration_oiio oiio_io_test.cpp oiio_wb_test.cpp oiio_filters_test.cpp oiio_subspace_test.cpp)
target_include_directories(appear_integration_oiio PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/support)
target_link_libraries(appear_integration_oiio PRIVATE appear::oiio appear::fixtures appear::manifold appear::subspace appear::color
  OpenImageIO::OpenImageIO GTest::gtest GTest::gtest_main appear::build_flags)
gtest_discover_tests(appear_integration_oiio TEST_PREFIX "integration.oiio."
  PROPERTIES LABELS integration ENVIRONMENT "APPEAR_SAMPLES=${APPEAR_SAMPLES_DIR}"
  DISCOVERY_TIMEOUT 60)

if(APPEAR_WITH_OPENMESH)
  add_executable(appear_integration_openmesh openmesh_scene_test.cpp openmesh_export_test.cpp)
  target_include_directories(appear_integration_openmesh PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/support)
  target_link_libraries(appear_integration_openmesh PRIVATE appear::openmesh appear::oiio appear::scene
    GTest::gtest GTest::gtest_main appear::build_flags)
  gtest_discover_tests(appear_integration_openmesh TEST_PREFIX "integration.openmesh."
    PROPERTIES LABELS integration ENVIRONMENT "APPEAR_SAMPLES=${APPEAR_SAMPLES_DIR}"
    DISCOVERY_TIMEOUT 60)
endif()
