# Host packages over core: file formats (no host SDK), OpenImageIO I/O and filters, the mesh
# adapter (OpenMesh, tinyobjloader; textures through OIIO), and the appear command line.
add_subdirectory(files)
if(APPEAR_WITH_OIIO)
  add_subdirectory(oiio)
  if(APPEAR_WITH_OPENMESH)
    add_subdirectory(openmesh)
  endif()
  add_subdirectory(cli)
endif()
