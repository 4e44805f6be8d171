# Host packages over core: OpenImageIO I/O and filters, and the appear command line.
if(APPEAR_WITH_OIIO)
  add_subdirectory(oiio)
  add_subdirectory(cli)
endif()
