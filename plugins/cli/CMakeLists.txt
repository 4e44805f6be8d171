# The appear command: thin verbs over core and the host packages, one file per verb.
add_executable(appear
  main.cpp progress_bar.cpp option_spelling.cpp
  verb_version.cpp verb_color.cpp verb_diff.cpp
  input_list.cpp batch.cpp batch_outputs.cpp validators.cpp class_mask.cpp manifold_acquire.cpp manifold_reduce.cpp verb_manifold.cpp verb_manifold_view.cpp
  verb_manifold_family.cpp verb_compress.cpp verb_recolour.cpp verb_subspace.cpp verb_subspace_build.cpp verb_subspace_inspect.cpp
  verb_subspace_edit.cpp verb_subspace_suggest.cpp verb_subspace_evaluate.cpp subspace_placement.cpp)
target_link_libraries(appear PRIVATE appear::oiio appear::files appear::balance appear::subspace appear::manifold appear::color appear::image appear::util
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt OpenImageIO::OpenImageIO
  appear::build_flags)
if(APPEAR_WITH_OCIO)
  target_sources(appear PRIVATE verb_ocio.cpp verb_wb.cpp)
  target_link_libraries(appear PRIVATE appear::ocio PkgConfig::OCIO)
  target_compile_definitions(appear PRIVATE APPEAR_HAVE_OCIO=1)
endif()
if(APPEAR_WITH_VTK)
  target_link_libraries(appear PRIVATE VTK::CommonCore)
  target_compile_definitions(appear PRIVATE APPEAR_HAVE_VTK=1)
endif()
if(APPEAR_WITH_OPENMESH)
  target_sources(appear PRIVATE verb_render.cpp verb_scene.cpp)
  target_link_libraries(appear PRIVATE appear::openmesh appear::render appear::radiance OpenMeshCore)
  target_compile_definitions(appear PRIVATE APPEAR_HAVE_OPENMESH=1)
endif()
appear_install_command(appear)
