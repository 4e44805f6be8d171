# CPack: two Debian packages from one build (cpack -G DEB in the build folder).
#   appear      the command, the shared libraries, the OIIO plugin and /etc/profile.d/appear.sh;
#               its Depends come from dpkg-shlibdeps
#   appear-dev  headers, the CMake package and pkg-config files; depends on appear (= version)
#               and on the -dev packages of the public dependencies
set(CPACK_PACKAGE_NAME appear)
set(CPACK_PACKAGE_VENDOR "appear developers")
set(CPACK_PACKAGE_CONTACT "appear developers <appear@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_COMPONENTS_ALL runtime profile development)
set(CPACK_COMPONENT_RUNTIME_GROUP appear)
set(CPACK_COMPONENT_PROFILE_GROUP appear)
set(CPACK_COMPONENT_DEVELOPMENT_GROUP dev)
set(CPACK_DEBIAN_APPEAR_PACKAGE_NAME appear)
set(CPACK_DEBIAN_APPEAR_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_APPEAR_PACKAGE_SHLIBDEPS ON)
# Our own libraries are inside the package: dpkg-shlibdeps must find them there, not ask for a
# package that provides them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR}/core ${PROJECT_BINARY_DIR}/plugins/files
  ${PROJECT_BINARY_DIR}/plugins/oiio ${PROJECT_BINARY_DIR}/plugins/openmesh ${PROJECT_BINARY_DIR}/ocio)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME appear-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(_dev_depends "appear (= ${PROJECT_VERSION}), libeigen3-dev, libglm-dev, libtbb-dev, pkg-config")
if(APPEAR_WITH_OIIO)
  string(APPEND _dev_depends ", libopenimageio-dev")
endif()
if(APPEAR_WITH_OCIO)
  string(APPEND _dev_depends ", libopencolorio-dev")
endif()
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${_dev_depends}")
include(CPack)
