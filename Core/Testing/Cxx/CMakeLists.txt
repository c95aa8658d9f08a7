# Unit tests of the core (GoogleTest alone, no pipeline, no OpenGL): tables, cell model, medium,
# Haar pyramid, the hierarchy's element tree and oracles, Monte Carlo, the conservative gather,
# the effects analysis, the progress of a run, the direct light and its first scattering, the
# voxel means of G, the multi-level gather's coarse levels and rays, the accuracy presets, the
# isotropic half-space of opaque voxels.
foreach (test IN ITEMS TestCubeTables TestCellModel TestMedium TestMonteCarlo TestHaarPyramid
    TestElementTree TestRefinementOracles TestTransportBalance TestEffects TestProgressPlan
    TestDirectLight TestFirstScattering TestVoxelMeans TestGatherPyramid TestAccuracyPresets
    TestHalfSpace)
  _gc_add_gtest(${test} LIBRARIES GlobalCube::Core)
  _gc_discover_tests(${test} TIMEOUT 900)
endforeach ()
_gc_write_test_environment()
