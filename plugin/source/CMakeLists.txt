vtk_module_add_module(SPHFlume::Source
  FORCE_STATIC
  CLASSES vtkSPHFlumeSource)
vtk_module_link(SPHFlume::Source PRIVATE sphflume_core)
set_target_properties(SPHFlumeSource PROPERTIES POSITION_INDEPENDENT_CODE ON)
paraview_add_server_manager_xmls(XMLS SPHFlumeSource.xml)
