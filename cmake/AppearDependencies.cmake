# Finds every dependency once, and mends the Debian 12 packaging faults in one place
# (docs/build.md lists them). All packages come from scripts/deps.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)  # core/scene's vectors
find_package(embree 3 REQUIRED)  # core/render's ray casting
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG)  # header-only: Boost.Graph's max-flow (core/image/grid_cut)
find_package(PkgConfig REQUIRED)

# plugins/files (always built): the manifold and histogram file formats.
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(zstd 1.4 CONFIG REQUIRED)  # .apc's entropy coder
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

if(APPEAR_WITH_OIIO)
  find_package(OpenImageIO 2.4 CONFIG REQUIRED)
  # Debian's OpenImageIO target lists /usr/include/opencv4, which does not exist unless
  # libopencv-dev is installed; CMake refuses to generate with a missing include dir.
  get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
  list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
  find_package(CLI11 2 CONFIG REQUIRED)
  find_package(fmt REQUIRED)
endif()

if(APPEAR_WITH_OCIO)
  # OpenColorIO's CMake config is broken on Debian (include dir "/include"): use pkg-config.
  pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
endif()

if(APPEAR_WITH_OPENMESH)
  # No version file is shipped, so no version may be asked for.
  find_package(OpenMesh REQUIRED)
  # OpenMesh's OBJ reader drops groups, material names and Ns: OBJ/MTL go through tinyobjloader.
  find_package(tinyobjloader CONFIG REQUIRED)  # no version: Debian 12 calls 2.0.0rc10 "2rc10"
endif()

if(APPEAR_WITH_VTK)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore)
endif()

if(APPEAR_WITH_TESTS)
  find_package(GTest REQUIRED)
endif()
if(APPEAR_WITH_BENCH)
  find_package(benchmark REQUIRED)
endif()
