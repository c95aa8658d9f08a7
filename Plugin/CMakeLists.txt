# The ParaView plugin: the GlobalCube::GlobalCube module (built once by the top level) with its
# server-manager proxies.
paraview_add_plugin(GlobalCubePlugin
  VERSION             "${PROJECT_VERSION}"
  MODULES             GlobalCube::GlobalCube
  SERVER_MANAGER_XML  GlobalCube.xml
  XML_DOCUMENTATION   OFF)
