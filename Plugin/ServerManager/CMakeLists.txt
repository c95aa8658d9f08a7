# GlobalCube::ServerManager: server-manager classes of the plugin (client-server wrapped by
# paraview_add_plugin, so that the XML can name them) and the defaults it registers on load.
vtk_module_add_module(GlobalCube::ServerManager
  CLASSES vtkSMGlobalCubeArrayListDomain
  SOURCES vtkGlobalCubePluginDefaults.cxx
  HEADERS vtkGlobalCubePluginDefaults.h)
