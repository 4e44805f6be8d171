# The mesh adapter: scene files <-> core's Scene. OBJ/MTL through tinyobjloader, PLY/OFF/STL
# through OpenMesh, textures through plugins/oiio. No mathematics here.
add_library(appear_openmesh src/scene_io.cpp src/obj_reader.cpp src/openmesh_reader.cpp src/scene_file.cpp src/obj_writer.cpp src/model_acquisition.cpp)
add_library(appear::openmesh ALIAS appear_openmesh)
appear_public_headers(appear_openmesh ${CMAKE_CURRENT_SOURCE_DIR}/include appear/openmesh)
target_link_libraries(appear_openmesh PUBLIC appear::scene appear::manifold appear::oiio
  PRIVATE appear::files appear::util fmt::fmt tinyobjloader::tinyobjloader OpenMeshCore nlohmann_json::nlohmann_json appear::build_flags)
appear_install_library(appear_openmesh openmesh)
