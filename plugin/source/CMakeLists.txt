vtk_module_add_module(SPHFlume::Source
  FORCE_STATIC
  CLASSES vtkSPHFlumeSource)
vtk_module_link(SPHFlume::Source PRIVATE sphflume_core)
vtk_module_set_properties(SPHFlume::Source POSITION_INDEPENDENT_CODE ON)
paraview_add_server_manager_xmls(XMLS SPHFlumeSource.xml)
