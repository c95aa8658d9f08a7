// SPDX-License-Identifier: BSD-3-Clause
#include "SceneLibrary.h"

#include "Settings.h"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace globalcube
{
namespace
{
/// Optical properties of one voxel of a gray scene, from its centre.
struct Voxel
{
  double Extinction = 0.0; ///< per unit length; +infinity: opaque
  double Albedo = 0.0;
  double Source = 0.0;
  double Anisotropy = 0.0;
};

using VoxelFunction = std::function<Voxel(double x, double y, double z)>;

bool Inside(double x, double y, double z, const std::array<double, 6>& box)
{
  return x >= box[0] && x <= box[1] && y >= box[2] && y <= box[3] && z >= box[4] && z <= box[5];
}

/// A grid of size^3 voxels on the cube [0, width]^3 with @p channels channels, all zero.
SceneArrays EmptyScene(int size, double width, int channels)
{
  SceneArrays scene;
  scene.Extent = { size, size, size };
  const double h = width / size;
  scene.Spacing = { h, h, h };
  scene.Origin = { 0.5 * h, 0.5 * h, 0.5 * h };
  scene.Channels = channels;
  const std::size_t values = static_cast<std::size_t>(size) * size * size * channels;
  scene.Source.resize(values);
  scene.Opacity.resize(values);
  scene.Albedo.resize(values);
  return scene;
}

/// Calls visit(voxel, x, y, z) at every voxel centre of @p scene.
template <typename Visit>
void ForEachCentre(const SceneArrays& scene, Visit&& visit)
{
  const int size = scene.Extent[0];
  const double h = scene.Spacing[0];
  std::size_t n = 0;
  for (int k = 0; k < size; ++k)
  {
    for (int j = 0; j < size; ++j)
    {
      for (int i = 0; i < size; ++i, ++n)
      {
        visit(n, (i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
      }
    }
  }
}

/// Opacity per voxel (OpacityUnitDistance = spacing): alpha = 1 - exp(-sigma h).
float VoxelOpacity(double extinction, double h)
{
  return std::isinf(extinction) ? 1.0f : static_cast<float>(-std::expm1(-extinction * h));
}

/// A gray scene on the cube [0, width]^3 sampled at voxel centres.
SceneArrays Sample(int size, double width, const VoxelFunction& voxel)
{
  SceneArrays scene = EmptyScene(size, width, 1);
  std::vector<float> anisotropy(scene.Source.size());
  bool anisotropic = false;
  ForEachCentre(scene,
    [&](std::size_t n, double x, double y, double z)
    {
      const Voxel v = voxel(x, y, z);
      scene.Source[n] = static_cast<float>(v.Source);
      scene.Opacity[n] = VoxelOpacity(v.Extinction, scene.Spacing[0]);
      scene.Albedo[n] = static_cast<float>(v.Albedo);
      anisotropy[n] = static_cast<float>(v.Anisotropy);
      anisotropic = anisotropic || v.Anisotropy != 0.0;
    });
  if (anisotropic)
  {
    scene.Anisotropy = std::move(anisotropy);
  }
  return scene;
}

/// One voxel of an RGB scene: gray extinction, coloured albedo and emission.
struct ColourVoxel
{
  double Extinction = 0.0;
  std::array<double, 3> Albedo = { 0.0, 0.0, 0.0 };
  std::array<double, 3> Source = { 0.0, 0.0, 0.0 };
};

/// An RGB room: the first of @p objects that contains a voxel's centre gives it its material,
/// else @p air.
struct ColourObject
{
  std::array<double, 6> Box;
  ColourVoxel Material;
};

SceneArrays SampleRoom(int size, const std::vector<ColourObject>& objects, const ColourVoxel& air)
{
  SceneArrays scene = EmptyScene(size, 1.0, 3);
  ForEachCentre(scene,
    [&](std::size_t n, double x, double y, double z)
    {
      const ColourVoxel* material = &air;
      for (const ColourObject& object : objects)
      {
        if (Inside(x, y, z, object.Box))
        {
          material = &object.Material;
          break;
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        scene.Source[3 * n + c] = static_cast<float>(material->Source[c]);
        scene.Opacity[3 * n + c] = VoxelOpacity(material->Extinction, scene.Spacing[0]);
        scene.Albedo[3 * n + c] = static_cast<float>(material->Albedo[c]);
      }
    });
  return scene;
}

/// An opaque surface of albedo @p albedo.
ColourVoxel Surface(const std::array<double, 3>& albedo)
{
  return ColourVoxel{ INFINITY, albedo, { 0.0, 0.0, 0.0 } };
}

/// An opaque, black lamp that shows radiance @p source.
ColourVoxel Lamp(const std::array<double, 3>& source)
{
  return ColourVoxel{ INFINITY, { 0.0, 0.0, 0.0 }, source };
}

struct SceneDefinition
{
  std::string Description;
  int DefaultSize;
  std::map<std::string, double> Parameters;
  std::function<SceneArrays(int, const std::map<std::string, double>&)> Build;
};

const std::map<std::string, SceneDefinition>& Definitions()
{
  static const std::map<std::string, SceneDefinition> definitions = {
    { "isothermal-cube",
      { "unit cube, uniform absorption kappa, no scattering, Source 1/pi (sigma T^4 = 1)", 32,
        { { "kappa", 1.0 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double kappa = p.at("kappa");
          return Sample(size, 1.0,
            [kappa](double, double, double) {
              return Voxel{ kappa, 0.0, 1.0 / M_PI };
            });
        } } },
    { "burns-christon",
      { "unit cube, kappa = 0.9 (1-2|x-.5|)(1-2|y-.5|)(1-2|z-.5|) + 0.1, Source 1/pi", 41, {},
        [](int size, const std::map<std::string, double>&)
        {
          return Sample(size, 1.0,
            [](double x, double y, double z)
            {
              const double kappa = 0.9 * (1.0 - 2.0 * std::fabs(x - 0.5)) *
                  (1.0 - 2.0 * std::fabs(y - 0.5)) * (1.0 - 2.0 * std::fabs(z - 0.5)) +
                0.1;
              return Voxel{ kappa, 0.0, 1.0 / M_PI };
            });
        } } },
    { "scattering-cube",
      { "unit cube, extinction beta, albedo, Henyey-Greenstein g, Source (1 - albedo)/pi", 32,
        { { "beta", 1.0 }, { "albedo", 0.5 }, { "g", 0.0 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double beta = p.at("beta");
          const double albedo = p.at("albedo");
          const double g = p.at("g");
          return Sample(size, 1.0,
            [beta, albedo, g](double, double, double) {
              return Voxel{ beta, albedo, (1.0 - albedo) / M_PI, g };
            });
        } } },
    { "point-source",
      { "a unit-power isotropic source in the centre voxel of a cube of width mean free paths, "
        "sigma_t = 1, scattering ratio c",
        49, { { "c", 0.5 }, { "width", 12.0 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double c = p.at("c");
          const double width = p.at("width");
          const double h = width / size;
          const double centre = (size / 2 + 0.5) * h;
          // Unit power: 4 pi sigma_t e h^3 = 1.
          const double source = 1.0 / (4.0 * M_PI * h * h * h);
          return Sample(size, width,
            [=](double x, double y, double z)
            {
              const bool centreVoxel = std::fabs(x - centre) < 0.5 * h &&
                std::fabs(y - centre) < 0.5 * h && std::fabs(z - centre) < 0.5 * h;
              return Voxel{ 1.0, c, centreVoxel ? source : 0.0 };
            });
        } } },
    { "wall",
      { "unit cube of scattering haze: a light in the left half, a one-voxel opaque wall at "
        "x = 0.5, a dark right half",
        32, { { "haze", 2.0 }, { "albedo", 0.5 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double haze = p.at("haze");
          const double albedo = p.at("albedo");
          const int wall = size / 2;
          const double h = 1.0 / size;
          return Sample(size, 1.0,
            [=](double x, double y, double z)
            {
              if (static_cast<int>(std::floor(x / h)) == wall)
              {
                return Voxel{ INFINITY, albedo, 0.0 };
              }
              const bool light = Inside(x, y, z, { 0.15, 0.35, 0.35, 0.65, 0.35, 0.65 });
              return Voxel{ haze, albedo, light ? 1.0 : 0.0 };
            });
        } } },
    { "haze-block",
      { "unit cube of scattering haze (Henyey-Greenstein g) with an opaque block and a dense "
        "emitting light",
        32, { { "haze", 1.0 }, { "albedo", 0.6 }, { "block-albedo", 0.4 }, { "g", 0.0 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double haze = p.at("haze");
          const double albedo = p.at("albedo");
          const double blockAlbedo = p.at("block-albedo");
          const double g = p.at("g");
          return Sample(size, 1.0,
            [=](double x, double y, double z)
            {
              if (Inside(x, y, z, { 0.55, 0.85, 0.2, 0.6, 0.3, 0.7 }))
              {
                return Voxel{ INFINITY, blockAlbedo, 0.0 };
              }
              if (Inside(x, y, z, { 0.15, 0.3, 0.6, 0.8, 0.4, 0.6 }))
              {
                return Voxel{ 5.0, 0.0, 1.0 };
              }
              return Voxel{ haze, albedo, 0.0, g };
            });
        } } },
    { "lounge",
      { "RGB room after the paper's Fig. 11: a red and a blue sofa, a semi-transparent green "
        "table with a yellow book, a ceiling lamp, floor and back wall, participating haze",
        64, { { "haze", 0.5 }, { "lamp", 20.0 }, { "table-opacity", 0.3 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double lamp = p.at("lamp");
          const ColourVoxel table{ -std::log1p(-p.at("table-opacity")) * size, { 0.5, 0.8, 0.5 },
            { 0.0, 0.0, 0.0 } };
          return SampleRoom(size,
            { { { 0.42, 0.58, 0.42, 0.58, 0.84, 0.9 }, Lamp({ lamp, 0.95 * lamp, 0.8 * lamp }) },
              { { 0.45, 0.55, 0.46, 0.54, 0.29, 0.35 }, Surface({ 0.8, 0.7, 0.1 }) },
              { { 0.33, 0.67, 0.4, 0.6, 0.25, 0.29 }, table },
              { { 0.1, 0.45, 0.62, 0.86, 0.06, 0.24 }, Surface({ 0.75, 0.15, 0.1 }) },
              { { 0.1, 0.45, 0.8, 0.9, 0.24, 0.45 }, Surface({ 0.75, 0.15, 0.1 }) },
              { { 0.55, 0.9, 0.14, 0.38, 0.06, 0.24 }, Surface({ 0.1, 0.2, 0.75 }) },
              { { 0.55, 0.9, 0.1, 0.2, 0.24, 0.45 }, Surface({ 0.1, 0.2, 0.75 }) },
              { { 0.0, 1.0, 0.0, 1.0, 0.0, 0.06 }, Surface({ 0.6, 0.6, 0.6 }) },
              { { 0.0, 1.0, 0.94, 1.0, 0.0, 1.0 }, Surface({ 0.7, 0.65, 0.55 }) } },
            ColourVoxel{ p.at("haze"), { 0.6, 0.6, 0.6 }, { 0.0, 0.0, 0.0 } });
        } } },
    { "entrance",
      { "RGB house entrance after the paper's Fig. 12: a square ceiling light, two small lights "
        "beside the door hidden behind red panels, floor, ceiling and front wall, thin haze",
        64, { { "haze", 0.3 }, { "ceiling-light", 10.0 }, { "door-lights", 40.0 } },
        [](int size, const std::map<std::string, double>& p)
        {
          const double ceiling = p.at("ceiling-light");
          const double door = p.at("door-lights");
          const ColourVoxel red = Surface({ 0.8, 0.1, 0.08 });
          const ColourVoxel doorLight = Lamp({ door, 0.9 * door, 0.7 * door });
          return SampleRoom(size,
            { { { 0.4, 0.6, 0.4, 0.6, 0.9, 0.94 }, Lamp({ ceiling, ceiling, ceiling }) },
              { { 0.27, 0.34, 0.84, 0.88, 0.34, 0.46 }, doorLight },
              { { 0.66, 0.73, 0.84, 0.88, 0.34, 0.46 }, doorLight },
              { { 0.24, 0.37, 0.78, 0.81, 0.3, 0.5 }, red },
              { { 0.63, 0.76, 0.78, 0.81, 0.3, 0.5 }, red },
              { { 0.4, 0.6, 0.86, 0.9, 0.06, 0.62 }, Surface({ 0.4, 0.25, 0.1 }) },
              { { 0.0, 1.0, 0.0, 1.0, 0.0, 0.06 }, Surface({ 0.5, 0.5, 0.5 }) },
              { { 0.0, 1.0, 0.0, 1.0, 0.94, 1.0 }, Surface({ 0.7, 0.7, 0.7 }) },
              { { 0.0, 1.0, 0.9, 1.0, 0.0, 1.0 }, Surface({ 0.75, 0.7, 0.6 }) } },
            ColourVoxel{ p.at("haze"), { 0.5, 0.5, 0.5 }, { 0.0, 0.0, 0.0 } });
        } } },
  };
  return definitions;
}

const SceneDefinition& Find(const std::string& name)
{
  const auto it = Definitions().find(name);
  if (it == Definitions().end())
  {
    std::string known;
    for (const auto& entry : Definitions())
    {
      known += (known.empty() ? "" : ", ") + entry.first;
    }
    throw std::invalid_argument("unknown scene '" + name + "' (known: " + known + ")");
  }
  return it->second;
}
} // namespace

Medium ToMedium(const SceneArrays& scene)
{
  Medium medium(scene.Extent, scene.Spacing, scene.Channels);
  const double unit = (scene.Spacing[0] + scene.Spacing[1] + scene.Spacing[2]) / 3.0;
  for (std::size_t n = 0; n < scene.Source.size(); ++n)
  {
    medium.Emission[n] = scene.Source[n];
    medium.Extinction[n] = Medium::ExtinctionFromOpacity(scene.Opacity[n], unit);
    medium.Albedo[n] = scene.Albedo[n];
    medium.Anisotropy[n] = scene.Anisotropy.empty() ? 0.0f : scene.Anisotropy[n];
  }
  return medium;
}

const std::map<std::string, std::string>& SceneLibrary::GetDescriptions()
{
  static const std::map<std::string, std::string> descriptions = []
  {
    std::map<std::string, std::string> result;
    for (const auto& entry : Definitions())
    {
      result[entry.first] = entry.second.Description;
    }
    return result;
  }();
  return descriptions;
}

std::map<std::string, double> SceneLibrary::GetDefaultParameters(const std::string& name)
{
  return Find(name).Parameters;
}

int SceneLibrary::GetDefaultSize(const std::string& name)
{
  return Find(name).DefaultSize;
}

SceneArrays SceneLibrary::Make(
  const std::string& name, int size, const std::map<std::string, double>& parameters)
{
  const SceneDefinition& definition = Find(name);
  std::map<std::string, double> values = definition.Parameters;
  for (const auto& entry : parameters)
  {
    if (values.find(entry.first) == values.end())
    {
      throw std::invalid_argument("scene '" + name + "' has no parameter '" + entry.first + "'");
    }
    values[entry.first] = entry.second;
  }
  if (size == 0)
  {
    size = definition.DefaultSize;
  }
  if (size < 1 || size > limits::MaximumSceneSize)
  {
    throw std::invalid_argument(
      "scene size must be between 1 and " + std::to_string(limits::MaximumSceneSize));
  }
  return definition.Build(size, values);
}

} // namespace globalcube
