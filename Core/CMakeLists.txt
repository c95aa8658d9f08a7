# GlobalCube::Core: the method in plain C++, no pipeline and no OpenGL. vtkSMPTools threads its loops.
set(classes
  AccuracyPresets
  CellModel
  CpuSweep
  CubeTables
  DirectLight
  DirectLightSweep
  DistributedSweep
  DiffusionPreconditioner
  Effects
  ElementTree
  FirstScattering
  FlatSolver
  GatherPyramid
  HaarPyramid
  HalfSpace
  HierarchicalSolver
  Medium
  MediumHierarchy
  MonteCarlo
  PhaseTables
  ProgressPlan
  RefinementOracles
  Relaxation
  SceneLibrary
  TransportBalance
  VoxelMeans)
set(headers
  Distribution.h
  Settings.h
  SweepOperator.h)
set(private_headers
  Discretisation.h
  FaceSlots.h
  FixedPointSums.h
  MultiLevelRay.h
  VoxelTraversal.h)

vtk_module_add_module(GlobalCube::Core
  CLASSES         ${classes}
  HEADERS         ${headers}
  PRIVATE_HEADERS ${private_headers})
