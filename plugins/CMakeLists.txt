# Host packages over core: file formats (no host SDK), OpenImageIO I/O and filters, and the
# appear command line.
add_subdirectory(files)
if(APPEAR_WITH_OIIO)
  add_subdirectory(oiio)
  add_subdirectory(cli)
endif()
