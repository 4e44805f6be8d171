# ImageBuf / file <-> core image. No mathematics here: colour decoding calls core.
add_library(appear_oiio src/image_io.cpp src/exr_layers.cpp src/image_buf_bridge.cpp src/white_balance.cpp src/manifold_filters.cpp src/subspace_filters.cpp src/imagebuf_access.cpp src/acquisition.cpp)
add_library(appear::oiio ALIAS appear_oiio)
appear_public_headers(appear_oiio ${CMAKE_CURRENT_SOURCE_DIR}/include appear/oiio)
target_link_libraries(appear_oiio PUBLIC appear::image appear::files appear::balance appear::manifold appear::subspace OpenImageIO::OpenImageIO PRIVATE appear::color OpenImageIO::OpenImageIO
  appear::build_flags)
appear_install_library(appear_oiio oiio)

# cmf.imageio.so: the OIIO format plugin for .cmf (stock iinfo / oiiotool / iv read manifolds).
add_library(cmf_imageio MODULE src/cmf_imageio.cpp)
set_target_properties(cmf_imageio PROPERTIES PREFIX "" OUTPUT_NAME "cmf.imageio" CXX_VISIBILITY_PRESET hidden)
target_link_libraries(cmf_imageio PRIVATE appear::files appear::manifold appear::color OpenImageIO::OpenImageIO
  appear::build_flags)
appear_install_oiio_plugin(cmf_imageio)
