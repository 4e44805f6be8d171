# Install-time script (see AppearInstall.cmake): writes a POSIX shell snippet that puts appear's
# OIIO plugin folder on $OIIO_LIBRARY_PATH once. In: APPEAR_ENV_FILE (relative to the prefix, or
# absolute), APPEAR_PLUGIN_DIR (relative to the prefix); CMAKE_INSTALL_PREFIX and DESTDIR are
# the install's own.
if(IS_ABSOLUTE "${APPEAR_ENV_FILE}")
  set(_file "$ENV{DESTDIR}${APPEAR_ENV_FILE}")
else()
  set(_file "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/${APPEAR_ENV_FILE}")
endif()
set(_dir "${CMAKE_INSTALL_PREFIX}/${APPEAR_PLUGIN_DIR}")
file(WRITE "${_file}" "# appear: lets OpenImageIO's tools (oiiotool, iinfo, iv) read .cmf manifolds through
# appear's format plugin, which OpenImageIO finds only through $OIIO_LIBRARY_PATH.
case \":\${OIIO_LIBRARY_PATH:-}:\" in
  *\":${_dir}:\"*) ;;
  *) OIIO_LIBRARY_PATH=\"${_dir}\${OIIO_LIBRARY_PATH:+:\$OIIO_LIBRARY_PATH}\"; export OIIO_LIBRARY_PATH ;;
esac
")
message(STATUS "Installing: ${_file}")
