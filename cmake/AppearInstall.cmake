# Installation: the appear command, the shared libraries with their public headers, the OIIO
# format plugin, a CMake package (find_package(appear COMPONENTS ...)), pkg-config files and a
# .deb through CPack. docs/install.md is the user's side of this file.
#
# Libraries go into three export sets, so that a consumer needs only the dependencies of what it
# asks for: "core" (util ... balance, files: Eigen, TBB), "oiio" (OpenImageIO), "ocio"
# (OpenColorIO through pkg-config, as Debian's CMake config for it is broken).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(APPEAR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/appear")
# OIIO 2.4 has no default plugin folder: plugins are found through $OIIO_LIBRARY_PATH or the
# plugin_searchpath attribute only, so ours gets a folder of its own to point those at.
set(APPEAR_INSTALL_OIIO_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/appear/oiio-plugins")

# RUNPATH relative to a file's own folder, so the installed tree can be moved (and a .deb in
# /usr needs nothing from the build tree).
function(appear_runpath_to_libdir out from_dir)
  file(RELATIVE_PATH _rel "/${from_dir}" "/${CMAKE_INSTALL_LIBDIR}")
  if(_rel STREQUAL "")
    set(${out} "$ORIGIN" PARENT_SCOPE)
  else()
    string(REGEX REPLACE "/$" "" _rel "${_rel}")
    set(${out} "$ORIGIN/${_rel}" PARENT_SCOPE)
  endif()
endfunction()

# The public headers of a library: every .h under base_dir/sub_dir, installed under include/
# with the same relative path (base_dir is also the build tree's include path).
function(appear_public_headers target base_dir sub_dir)
  file(GLOB_RECURSE _headers CONFIGURE_DEPENDS "${base_dir}/${sub_dir}/*.h")
  target_sources(${target} PUBLIC FILE_SET HEADERS BASE_DIRS "${base_dir}" FILES ${_headers})
endfunction()

# A shipped library: exported as appear::<name without the appear_ prefix> in `export_set`,
# versioned, runtime files in the runtime component, headers and the .so link in development.
function(appear_install_library target export_set)
  string(REGEX REPLACE "^appear_" "" _name "${target}")
  appear_runpath_to_libdir(_runpath "${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${_name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "${_runpath}")
  install(TARGETS ${target} EXPORT appear-${export_set}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
      NAMELINK_COMPONENT development
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
    FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
  set_property(GLOBAL APPEND PROPERTY APPEAR_EXPORT_SETS ${export_set})
  # The package config and pkg-config files are written from these (one list of components).
  set_property(GLOBAL APPEND PROPERTY APPEAR_EXPORT_${export_set}_TARGETS ${target})
endfunction()

function(appear_install_command target)
  appear_runpath_to_libdir(_runpath "${CMAKE_INSTALL_BINDIR}")
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${_runpath}")
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endfunction()

function(appear_install_oiio_plugin target)
  appear_runpath_to_libdir(_runpath "${APPEAR_INSTALL_OIIO_PLUGINDIR}")
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${_runpath}")
  install(TARGETS ${target} LIBRARY DESTINATION ${APPEAR_INSTALL_OIIO_PLUGINDIR} COMPONENT runtime)
endfunction()

# One pkg-config file: `libs` are our library names, `requires` the public pkg-config
# dependencies (in the form pkg-config reads).
function(appear_install_pkgconfig file description requires libs)
  set(APPEAR_PC_NAME "${file}")
  set(APPEAR_PC_DESCRIPTION "${description}")
  file(RELATIVE_PATH APPEAR_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" APPEAR_PC_TO_PREFIX "${APPEAR_PC_TO_PREFIX}")
  set(APPEAR_PC_REQUIRES "${requires}")
  list(TRANSFORM libs PREPEND "-l")
  list(JOIN libs " " APPEAR_PC_LIBS)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/appear.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${file}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${file}.pc
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)
endfunction()

# Called once, after every target exists.
function(appear_install_package)
  get_property(_sets GLOBAL PROPERTY APPEAR_EXPORT_SETS)
  list(REMOVE_DUPLICATES _sets)
  foreach(_set ${_sets})
    install(EXPORT appear-${_set} NAMESPACE appear:: FILE appear-${_set}-targets.cmake
      DESTINATION ${APPEAR_INSTALL_CMAKEDIR} COMPONENT development)
  endforeach()

  # For appearConfig.cmake: each component with its export set.
  set(APPEAR_INSTALLED_SETS "${_sets}")
  set(APPEAR_COMPONENT_SETS "")
  set(APPEAR_COMPONENTS "")
  foreach(_set ${_sets})
    get_property(_targets GLOBAL PROPERTY APPEAR_EXPORT_${_set}_TARGETS)
    foreach(_target ${_targets})
      string(REGEX REPLACE "^appear_" "" _name "${_target}")
      string(APPEND APPEAR_COMPONENT_SETS "set(_appear_set_of_${_name} ${_set})\n")
      list(APPEND APPEAR_COMPONENTS ${_name})
    endforeach()
  endforeach()
  list(JOIN APPEAR_COMPONENTS ", " APPEAR_COMPONENTS)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/appearConfig.cmake.in
    ${PROJECT_BINARY_DIR}/cmake/appearConfig.cmake
    INSTALL_DESTINATION ${APPEAR_INSTALL_CMAKEDIR}
    PATH_VARS APPEAR_INSTALL_OIIO_PLUGINDIR CMAKE_INSTALL_BINDIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/appearConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/appearConfig.cmake
    ${PROJECT_BINARY_DIR}/cmake/appearConfigVersion.cmake
    DESTINATION ${APPEAR_INSTALL_CMAKEDIR} COMPONENT development)

  # Dependents before their dependencies, as a static link line wants them.
  get_property(_core GLOBAL PROPERTY APPEAR_EXPORT_core_TARGETS)
  list(REVERSE _core)
  appear_install_pkgconfig(appear "appear core: colour manifolds, subspaces, white balance, scenes, file formats"
    "eigen3 glm tbb" "${_core}")
  if("oiio" IN_LIST _sets)
    appear_install_pkgconfig(appear-oiio "appear's OpenImageIO filters and image I/O"
      "appear = ${PROJECT_VERSION}, OpenImageIO" "appear_oiio")
  endif()
  if("ocio" IN_LIST _sets)
    appear_install_pkgconfig(appear-ocio "appear's OpenColorIO-style manifold transforms"
      "appear = ${PROJECT_VERSION}, OpenColorIO" "appear_ocio")
  endif()

  # The shell's side of the plugin folder, written at install time because only then is the
  # prefix known (cmake --install --prefix, CPack's /usr): share/appear/appear-env.sh for users
  # of a prefix install to source, and /etc/profile.d/appear.sh in the .deb (the "profile"
  # component, which only CPack installs).
  set(_write "${PROJECT_SOURCE_DIR}/cmake/AppearWriteEnv.cmake")
  install(CODE "set(APPEAR_ENV_FILE \"${CMAKE_INSTALL_DATADIR}/appear/appear-env.sh\")
    set(APPEAR_PLUGIN_DIR \"${APPEAR_INSTALL_OIIO_PLUGINDIR}\")
    include(\"${_write}\")" COMPONENT runtime)
  install(CODE "set(APPEAR_ENV_FILE /etc/profile.d/appear.sh)
    set(APPEAR_PLUGIN_DIR \"${APPEAR_INSTALL_OIIO_PLUGINDIR}\")
    include(\"${_write}\")" COMPONENT profile EXCLUDE_FROM_ALL)
endfunction()
