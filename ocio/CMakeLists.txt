# OpenColorIO-style manifold transforms: ManifoldTransform + processor (direct), bakers to CLF
# and .cube, and config writers. Mathematics stays in core/manifold (look, look_table).
add_library(appear_ocio src/ManifoldTransform.cpp src/ManifoldProcessor.cpp src/Bake.cpp src/Config.cpp)
add_library(appear::ocio ALIAS appear_ocio)
target_include_directories(appear_ocio PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(appear_ocio PUBLIC appear::manifold appear::color PkgConfig::OCIO PRIVATE fmt::fmt appear::build_flags)
