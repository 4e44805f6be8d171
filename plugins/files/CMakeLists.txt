# Files without a host SDK: atomic writes, output guards, the .cmf manifold format and the
# histogram shard format, the radiance cache file. No mathematics here: values are converted and validated, never computed.
add_library(appear_files src/atomic_file.cpp src/output_guard.cpp src/output_folder.cpp src/cmf_format.cpp src/histogram_file.cpp src/spectra_mat.cpp src/colour_csv.cpp src/family_file.cpp src/chroma_file.cpp src/subspace_file.cpp src/strokes_json.cpp src/file_name.cpp src/look_node_cache.cpp src/storage_type.cpp src/cache_file.cpp)
add_library(appear::files ALIAS appear_files)
appear_public_headers(appear_files ${CMAKE_CURRENT_SOURCE_DIR}/include appear/files)
target_link_libraries(appear_files PUBLIC appear::manifold appear::subspace appear::radiance appear::color PRIVATE ZLIB::ZLIB zstd::libzstd_shared nlohmann_json::nlohmann_json PkgConfig::MATIO
  appear::build_flags)
appear_install_library(appear_files core)
