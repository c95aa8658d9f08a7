# The ParaView plugin: the filters and the OpenGL backend (modules built once by the top level) with
# the server-manager proxies. The backend registers itself with VTK's object factory as the plugin
# loads; a server without it runs the filters on the CPU.
paraview_add_plugin(GlobalCubePlugin
  VERSION             "${PROJECT_VERSION}"
  MODULES             GlobalCube::Filters GlobalCube::BackendOpenGL GlobalCube::ServerManager
  SERVER_MANAGER_XML  GlobalCube.xml
  INITIALIZERS        vtkGlobalCubeRegisterPluginDefaults
  EXTRA_INCLUDES      vtkGlobalCubePluginDefaults.h
  XML_DOCUMENTATION   OFF)
