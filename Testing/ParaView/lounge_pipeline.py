"""The pipeline the ParaView tests share: the plugin loaded, its scene source building the lounge,
and its radiosity filter on it with its default arrays (Source, Opacity, Albedo by name) on the CPU
backend."""
import paraview.simple as pv


def lounge_radiosity(plugin, size, levels):
    """The Global Cube Radiosity proxy on the lounge scene of size^3 voxels, FrameBufferSize 4."""
    # Without a namespace, LoadPlugin adds the plugin's proxies to paraview.simple.
    pv.LoadPlugin(plugin)
    scene = pv.GlobalCubeScene(SceneName="lounge", Size=size)
    radiosity = pv.GlobalCubeRadiosity(Input=scene)
    radiosity.FrameBufferSize = 4
    radiosity.HierarchyLevels = levels
    radiosity.Backend = "CPU"
    return radiosity
