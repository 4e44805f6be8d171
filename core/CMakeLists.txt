# Core: the science. No host SDK, no file formats, no printing (docs/architecture.md).
# One target per component, each with an appear:: alias. Layering: util <- image <- color.
# (The image container sits below colour so that colour's batch conversions take image views.)
function(appear_core_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(appear_${name} ${ARG_SOURCES})
  add_library(appear::${name} ALIAS appear_${name})
  appear_public_headers(appear_${name} ${CMAKE_CURRENT_SOURCE_DIR}/include appear/${name})
  target_link_libraries(appear_${name} PUBLIC ${ARG_DEPENDS} PRIVATE appear::build_flags)
  appear_install_library(appear_${name} core)
endfunction()

appear_core_component(util
  SOURCES src/util/build_info.cpp src/util/check.cpp src/util/parallel.cpp src/util/progress.cpp src/util/rng.cpp
          src/util/statistics.cpp src/util/memory.cpp
  DEPENDS TBB::tbb Threads::Threads)

target_compile_definitions(appear_util PRIVATE APPEAR_VERSION_STRING="${PROJECT_VERSION}")
# Eigen is only in build_info.cpp's private headers for util.
target_link_libraries(appear_util PRIVATE Eigen3::Eigen)

appear_core_component(image
  SOURCES src/image/image.cpp src/image/sample.cpp src/image/resize.cpp
          src/image/gaussian_blur.cpp src/image/bilateral_exact.cpp src/image/bilateral_lattice.cpp src/image/permutohedral.cpp
          src/image/bilateral.cpp src/image/colormap.cpp src/image/components.cpp src/image/metrics.cpp
          src/image/tonemap.cpp src/image/domain_transform.cpp src/image/draw.cpp src/image/fill_holes.cpp src/image/mask.cpp src/image/compose.cpp src/image/contact_sheet.cpp src/image/plane_prediction.cpp
          src/image/grid_cut.cpp src/image/gaussian_mixture.cpp src/image/grab_cut.cpp
  DEPENDS appear::util)
# Boost.Graph's max-flow is header-only and private to grid_cut.cpp: installed packages of appear
# never ask for Boost.
target_link_libraries(appear_image PRIVATE $<BUILD_INTERFACE:Boost::headers>)

appear_core_component(color
  SOURCES src/color/srgb.cpp src/color/xyz.cpp src/color/lab.cpp src/color/delta_e.cpp src/color/delta_e_fast.cpp src/color/delta_e_batch.cpp
          src/color/adaptation.cpp src/color/angular_error.cpp src/color/image_comparison.cpp src/color/lut3d.cpp src/color/shaper.cpp
          src/color/convert_image.cpp src/color/delta_e_image.cpp
          src/color/spectral.cpp src/color/spectra_matching.cpp
  DEPENDS appear::image appear::util Eigen3::Eigen)

appear_core_component(manifold
  SOURCES src/manifold/histogram.cpp src/manifold/manifold.cpp src/manifold/projection.cpp src/manifold/soft_nearest_sums.cpp
          src/manifold/reduce.cpp src/manifold/reduce_pca.cpp src/manifold/reduce_mds.cpp src/manifold/reduce_som.cpp
          src/manifold/top_eigen.cpp src/manifold/quality.cpp src/manifold/acquire.cpp src/manifold/acquisition.cpp src/manifold/palette.cpp src/manifold/family.cpp src/manifold/cube_view.cpp
          src/manifold/chart.cpp src/manifold/look.cpp src/manifold/look_table.cpp src/manifold/compression.cpp src/manifold/compression_baselines.cpp src/manifold/codebook.cpp src/manifold/chroma_coords.cpp src/manifold/recolour.cpp
  DEPENDS appear::color appear::image appear::util Eigen3::Eigen)

appear_core_component(subspace
  SOURCES src/subspace/flow.cpp src/subspace/alignment_graph.cpp src/subspace/patch_match.cpp
          src/subspace/flow_regularize.cpp src/subspace/pairwise_alignment.cpp src/subspace/canvas.cpp src/subspace/collection_alignment.cpp src/subspace/subspace.cpp src/subspace/subspace_render.cpp src/subspace/alignment_pictures.cpp src/subspace/edit.cpp src/subspace/colour_transfer.cpp src/subspace/transfer.cpp src/subspace/suggest.cpp src/subspace/baselines.cpp src/subspace/class_subspace.cpp src/subspace/query_alignment.cpp src/subspace/image_edit.cpp src/subspace/instance.cpp src/subspace/colourisation.cpp src/subspace/edit_tasks.cpp src/subspace/edit_quality.cpp src/subspace/edit_evaluation.cpp src/subspace/stroke_residual.cpp src/subspace/stroke_folds.cpp
  DEPENDS appear::color appear::image appear::manifold appear::util Eigen3::Eigen)
# The patch-matching kernels: vectorised square roots need no errno (inputs are sums of squares).
# The vectorised kernels: without errno and trapping semantics GCC turns sqrt into one instruction
# and if-converts the selects, so their loops vectorise (and their AVX2 clones run 8 lanes).
set_source_files_properties(src/color/delta_e_batch.cpp src/manifold/soft_nearest_sums.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
set_source_files_properties(src/subspace/patch_match.cpp src/subspace/alignment_graph.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
# GCC 12 false positives inside Boost.Graph's max-flow at -O3 (its optional edge iterators).
set_source_files_properties(src/image/grid_cut.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
# GCC 12 false positive inside libstdc++'s std::regex under -O2 -fsanitize (see the file).
set_source_files_properties(src/color/spectra_matching.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# The 3D half (issue 17 on): scenes in the thesis's Phong model.
appear_core_component(scene
  SOURCES src/scene/phong.cpp src/scene/scene.cpp src/scene/cameras.cpp src/scene/texture_coverage.cpp
  DEPENDS appear::color appear::image appear::util glm::glm)

# Rendering (issue 17): Embree ray casting. Embree is private: no Embree type in a header.
appear_core_component(render
  SOURCES src/render/ray_tracer.cpp src/render/camera_rays.cpp src/render/surface.cpp src/render/gbuffer.cpp
          src/render/lights.cpp src/render/direct_light.cpp src/render/path_tracer.cpp
          src/render/effect_plan.cpp src/render/render_frame.cpp src/render/environment_sampling.cpp
  DEPENDS appear::scene appear::image appear::util)
target_link_libraries(appear_render PRIVATE embree)
# Radiance caching (issue 18, thesis ch. 3): paraboloid maps of incident light at points on the
# surfaces, pre-convolved into MIP chains, and the baselines (irradiance caching, SH radiance
# caching) on the same caches.
appear_core_component(radiance
  SOURCES src/radiance/paraboloid.cpp src/radiance/cache_placement.cpp src/radiance/cache_fill.cpp src/radiance/preconvolution.cpp
          src/radiance/spherical_harmonics.cpp src/radiance/sh_caches.cpp src/radiance/cache_index.cpp
          src/radiance/cache_shading.cpp src/radiance/cache_bounces.cpp src/radiance/cache_densify.cpp
          src/radiance/cached_render.cpp
  DEPENDS appear::render appear::scene appear::image appear::util glm::glm Eigen3::Eigen)

# The shading loops: a square root per sample, which with errno semantics is a call guarded by a
# branch (every argument is a sum of squares or a clamped cosine, never negative).
set_source_files_properties(src/render/direct_light.cpp src/render/path_tracer.cpp src/render/lights.cpp
  src/render/surface.cpp src/render/camera_rays.cpp src/render/render_frame.cpp
  src/radiance/cache_shading.cpp src/radiance/sh_caches.cpp src/radiance/spherical_harmonics.cpp
  src/radiance/preconvolution.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")

appear_core_component(balance
  SOURCES src/balance/baselines.cpp src/balance/on_manifold.cpp src/balance/illuminant_prior.cpp src/balance/error_stats.cpp src/balance/ground_truth.cpp src/balance/evaluation.cpp src/balance/class_photo_evaluation.cpp src/balance/white_balance.cpp src/balance/confidence_calibration.cpp
  DEPENDS appear::manifold appear::color appear::image appear::util)
