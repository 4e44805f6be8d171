# OpenColorIO-style manifold transforms: ManifoldTransform + processor (direct), bakers to CLF
# and .cube, and config writers. Mathematics stays in core/manifold (look, look_table).
add_library(appear_ocio src/ManifoldTransform.cpp src/ManifoldProcessor.cpp src/Bake.cpp src/BakeLooks.cpp src/Config.cpp)
add_library(appear::ocio ALIAS appear_ocio)
appear_public_headers(appear_ocio ${CMAKE_CURRENT_SOURCE_DIR}/include appear/ocio)
target_link_libraries(appear_ocio PUBLIC appear::manifold appear::balance appear::color PkgConfig::OCIO PRIVATE fmt::fmt appear::build_flags)
appear_install_library(appear_ocio ocio)

# The GPU path: OCIO's GLSL run headless through OSMesa (a separate target: only what needs GL
# links it).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(appear_ocio_gpu src/GpuApply.cpp)
add_library(appear::ocio_gpu ALIAS appear_ocio_gpu)
target_link_libraries(appear_ocio_gpu PUBLIC appear::ocio PkgConfig::OCIO PRIVATE PkgConfig::OSMESA appear::build_flags)
appear_install_library(appear_ocio_gpu ocio)
