# GlobalCube::Filters: the VTK algorithms. They run on the CPU backend of GlobalCube::Core alone; a
# module that IMPLEMENTS this one (GlobalCube::BackendOpenGL) overrides vtkGlobalCubeSweepBackend.
set(classes
  vtkGlobalCubeMonteCarlo
  vtkGlobalCubeRadiosity
  vtkGlobalCubeScene
  vtkGlobalCubeSweepBackend
  vtkGlobalCubeVolumeAlgorithm)
set(private_classes
  vtkGlobalCubeControllerDistribution
  vtkGlobalCubeInputConversion
  vtkGlobalCubeSummary)

vtk_module_add_module(GlobalCube::Filters
  CLASSES         ${classes}
  PRIVATE_CLASSES ${private_classes})
