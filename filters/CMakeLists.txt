# Post-processing filters for particles, sph-flume's or other codes' (configurable array
# names). The gauge and probe arithmetic is the core's sph::GaugeIndex.
vtk_module_add_module(SPHFlume::Filters
  FORCE_STATIC
  CLASSES
    vtkSPHParticleFilter
    vtkSPHFreeSurface
    vtkSPHWaveGauge
    vtkSPHPlatePressure
  SOURCES
    sphParticleData.cxx
    sphPlateOutputs.cxx
  PRIVATE_HEADERS
    sphParticleData.h
    sphPlateOutputs.h)
vtk_module_link(SPHFlume::Filters PRIVATE sphflume_core)
vtk_module_include(SPHFlume::Filters PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
vtk_module_set_properties(SPHFlume::Filters POSITION_INDEPENDENT_CODE ON)
paraview_add_server_manager_xmls(XMLS SPHFlumeFilters.xml)
