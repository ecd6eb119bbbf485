# The SPHFlume ParaView plugin: the "SPH Flume" source (plugin/source) and the filters
# (filters/), both built as static VTK modules into one plugin library.
paraview_add_plugin(SPHFlume
  VERSION "${PROJECT_VERSION}"
  MODULES SPHFlume::Source SPHFlume::Filters
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/source/vtk.module"
    "${PROJECT_SOURCE_DIR}/filters/vtk.module"
  # Debian's ParaView has no Qt help generator for plugins; the XML's <Documentation>
  # elements still show as tooltips and in the Python help().
  XML_DOCUMENTATION OFF)
