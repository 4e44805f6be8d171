# The external tier (scripts/test --external): comparisons against independent programs that the
# default suite does not install. Blender's Cycles against appear's path tracer on the sample
# scenes (compare_cycles.py); the test skips (exit 77) where blender is not installed.
add_test(NAME external.cycles_compare COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cycles_compare_test.sh)
set_tests_properties(external.cycles_compare PROPERTIES LABELS external SKIP_RETURN_CODE 77
  TIMEOUT 1800
  ENVIRONMENT "APPEAR=$<TARGET_FILE:appear>;APPEAR_SAMPLES=${APPEAR_SAMPLES_DIR};APPEAR_SOURCE=${PROJECT_SOURCE_DIR}")
