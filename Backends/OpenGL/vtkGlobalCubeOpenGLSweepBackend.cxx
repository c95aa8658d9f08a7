// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeOpenGLSweepBackend.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "GatherPyramid.h"
#include "HalfSpace.h"
#include "Medium.h"
#include "PhaseTables.h"
#include "SweepOperator.h"
#include "TransportBalance.h"
#include "vtkGlobalCubeOffscreenWindow.h"

#include "vtkGlobalCubeCellModel.h"
#include "vtkGlobalCubeExpandFS.h"
#include "vtkGlobalCubeGlobalCubeCommon.h"
#include "vtkGlobalCubeMaximumFS.h"
#include "vtkGlobalCubeMultiLevelRay.h"
#include "vtkGlobalCubeProjectionFS.h"
#include "vtkGlobalCubeReductionFS.h"
#include "vtkGlobalCubeSigmaFS.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <X11/Xlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkGlobalCubeOpenGLSweepBackend);

// The backend's Device is the headless window's.
static_assert(vtkGlobalCubeOffscreenWindow::AUTO == vtkGlobalCubeSweepBackend::AUTO_DEVICE &&
    vtkGlobalCubeOffscreenWindow::SOFTWARE == vtkGlobalCubeSweepBackend::SOFTWARE &&
    vtkGlobalCubeOffscreenWindow::GPU == vtkGlobalCubeSweepBackend::GPU,
  "the device numbers of the window and of the backend differ");

namespace
{
using globalcube::FaceCount;

/// Draw buffers of the projection pass (radiance, three face slots).
constexpr int AtlasTargets = 4;
/// Texture units one pass binds at most (the reduction pass).
constexpr int TexturesPerPass = 14;
/// Layers of the pixel-table texture (see Shaders/GlobalCubeCommon.glsl).
constexpr int PixelLayers = 7;

/// The fragment shader of a pass: VTK's declarations, the channel count and @p defines, the shared
/// code (and the cell model's for the passes that evaluate it).
std::string PassSource(
  const char* pass, int channels, bool cellModel = false, const std::string& defines = "")
{
  // Bit casts (template steps) are core in GLSL 3.30; VTK declares 1.50 on a 3.2 context.
  return std::string("//VTK::System::Dec\n#extension GL_ARB_shader_bit_encoding : require\n"
                     "#define CHANNELS ") +
    std::to_string(channels) + "\n" + defines + vtkGlobalCubeGlobalCubeCommon +
    (cellModel ? vtkGlobalCubeCellModel : "") + pass;
}

/// The projection pass of a gather with @p coarseLevels coarse levels (0: single-level): the
/// multi-level walk (MultiLevelRay.glsl) in its place in the ray's compositing.
std::string ProjectionSource(int channels, int coarseLevels)
{
  std::string source = PassSource(vtkGlobalCubeProjectionFS, channels, false,
    "#define COARSE_LEVELS " + std::to_string(coarseLevels) + "\n");
  vtkShaderProgram::Substitute(
    source, "//VTK::MultiLevelRay::Impl", coarseLevels > 0 ? vtkGlobalCubeMultiLevelRay : "");
  return source;
}

int GetInteger(GLenum name)
{
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

/// A float texture of @p components (1..4) per texel, nearest sampling (the passes use texelFetch).
vtkSmartPointer<vtkTextureObject> NewFloatTexture(vtkOpenGLRenderWindow* window, int components)
{
  static const unsigned int internalFormats[4] = { GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F };
  static const unsigned int formats[4] = { GL_RED, GL_RG, GL_RGB, GL_RGBA };
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetInternalFormat(internalFormats[components - 1]);
  texture->SetFormat(formats[components - 1]);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  return texture;
}

/// Throw when the last allocation ran the device out of memory (OpenGL reports it only there).
void ThrowIfOutOfMemory(const std::string& what)
{
  if (glGetError() == GL_OUT_OF_MEMORY)
  {
    throw std::runtime_error("the OpenGL device has no memory left for " + what);
  }
}

void Upload3D(vtkTextureObject* texture, int width, int height, int depth, int components,
  const std::vector<float>& values)
{
  while (glGetError() != GL_NO_ERROR)
  {
    // earlier errors are not this allocation's
  }
  const std::string what = "a float 3D texture of " + std::to_string(width) + " x " +
    std::to_string(height) + " x " + std::to_string(depth);
  if (!texture->Create3DFromRaw(width, height, depth, components, VTK_FLOAT,
        const_cast<float*>(values.empty() ? nullptr : values.data())))
  {
    throw std::runtime_error("the OpenGL context refused " + what);
  }
  ThrowIfOutOfMemory(what);
}

/// Read a whole texture back (one level, float components).
void Download(vtkTextureObject* texture, std::vector<float>& values)
{
  values.resize(static_cast<std::size_t>(texture->GetWidth()) * texture->GetHeight() *
    std::max(1u, texture->GetDepth()) * texture->GetComponents());
  texture->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(texture->GetTarget(), 0,
    texture->GetFormat(VTK_FLOAT, texture->GetComponents(), false), GL_FLOAT, values.data());
  texture->Deactivate();
}

/**
 * Route fragment outputs 0..n-1 to colour attachments 0..n-1 of the bound draw framebuffer.
 * (vtkOpenGLFramebufferObject::ActivateDrawBuffers goes through vtkOpenGLState's cache, which
 * in VTK 9.2 leaves all but the first buffer at GL_NONE here.)
 */
void DrawBuffers(int n)
{
  std::array<GLenum, 8> buffers;
  for (int i = 0; i < n; ++i)
  {
    buffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  glDrawBuffers(n, buffers.data());
}

/**
 * Make layer @p layer of the 3D textures @p targets the colour attachments 0, 1, ... of the bound
 * draw framebuffer, detach the rest (a texture the pass samples must not stay attached), and route
 * the fragment outputs to them. (vtkOpenGLFramebufferObject::AddColorAttachment does not reach
 * a 3D texture's layers in VTK 9.2.)
 */
void AttachLayers(std::initializer_list<vtkTextureObject*> targets, unsigned int layer)
{
  constexpr int attachments = 4;
  int index = 0;
  for (vtkTextureObject* texture : targets)
  {
    glFramebufferTexture3D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + index++, GL_TEXTURE_3D,
      texture->GetHandle(), 0, layer);
  }
  for (int unused = index; unused < attachments; ++unused)
  {
    glFramebufferTexture3D(
      GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + unused, GL_TEXTURE_3D, 0, 0, 0);
  }
  DrawBuffers(index);
}

/**
 * The OpenGL state of the passes, for the lifetime of this object: no blending, depth test or
 * scissor (the passes write float results), VTK's framebuffer bindings and viewport restored
 * afterwards.
 */
class PassState
{
public:
  explicit PassState(vtkOpenGLRenderWindow* window)
    : State(window->GetState())
    , Blend(State, GL_BLEND)
    , Depth(State, GL_DEPTH_TEST)
    , Scissor(State, GL_SCISSOR_TEST)
    , Viewport(State)
  {
    this->State->vtkglDisable(GL_BLEND);
    this->State->vtkglDisable(GL_DEPTH_TEST);
    this->State->vtkglDisable(GL_SCISSOR_TEST);
    this->State->PushFramebufferBindings();
  }
  ~PassState() { this->State->PopFramebufferBindings(); }
  PassState(const PassState&) = delete;
  PassState& operator=(const PassState&) = delete;

private:
  vtkOpenGLState* State;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable Depth;
  vtkOpenGLState::ScopedglEnableDisable Scissor;
  vtkOpenGLState::ScopedglViewport Viewport;
};

/// A fragment-shader pass over a full-viewport quad.
class Pass
{
public:
  Pass(vtkOpenGLRenderWindow* window, const std::string& source)
    : Window(window)
    , Quad(window, nullptr, source.c_str(), "")
  {
    if (!this->Quad.Program || !this->Quad.Program->GetCompiled())
    {
      throw std::runtime_error("a global cube shader does not compile on this context: " +
        std::string(this->Quad.Program ? this->Quad.Program->GetError() : "no program"));
    }
  }

  vtkShaderProgram* Use()
  {
    this->Window->GetShaderCache()->ReadyShaderProgram(this->Quad.Program);
    return this->Quad.Program;
  }

  /// Bind @p texture to a unit and the sampler @p name to it (released by Draw).
  void Bind(const char* name, vtkTextureObject* texture)
  {
    texture->Activate();
    this->Quad.Program->SetUniformi(name, texture->GetTextureUnit());
    this->Bound.push_back(texture);
  }

  void Draw()
  {
    this->Quad.Render();
    for (vtkTextureObject* texture : this->Bound)
    {
      texture->Deactivate();
    }
    this->Bound.clear();
  }

private:
  vtkOpenGLRenderWindow* Window;
  vtkOpenGLQuadHelper Quad;
  std::vector<vtkTextureObject*> Bound;
};

/// The faces of one sweep's input or output, channel c at z + c nz: faces 0..3 in Low; faces 4
/// and 5 in High, with the extinction beside them (the projection reads both in one fetch).
struct FaceTextures
{
  vtkSmartPointer<vtkTextureObject> Low;
  vtkSmartPointer<vtkTextureObject> High;
};

class GpuSweep : public globalcube::SweepOperator
{
public:
  GpuSweep(vtkOpenGLRenderWindow* window, const std::string& description,
    const globalcube::SweepContext& context, std::size_t atlasBytes)
    : Window(window)
    , Description(description)
    , Context(context)
    , Extent(context.TheMedium.GetExtent())
    , Channels(context.TheMedium.GetNumberOfChannels())
    , Resolution(context.Tables.GetResolution())
    , TileWidth(3 * Resolution)
    , TileHeight(2 * Resolution)
    , CoarseLevels(context.Pyramid ? context.Pyramid->GetNumberOfLevels() : 0)
    , Projection(window, ProjectionSource(Channels, CoarseLevels))
    , Reduction(window,
        PassSource(vtkGlobalCubeReductionFS, Channels, true,
          "#define SURFACE_ESCAPE_NODES " +
            std::to_string(globalcube::HalfSpace::EscapeTableNodes) + "\n"))
    , Maximum(window, PassSource(vtkGlobalCubeMaximumFS, Channels))
    , Expansion(window, PassSource(vtkGlobalCubeExpandFS, Channels))
    , Last(context.TheMedium.GetNumberOfVoxels())
  {
    this->Window->MakeCurrent();
    this->PlanBatches(atlasBytes);
    this->UploadTables();
    this->UploadMedium();
    for (FaceTextures* faces :
      { &this->Input, &this->Output, &this->Correction, &this->Coupling, &this->MeanWeight })
    {
      faces->Low = NewFloatTexture(window, 4);
      faces->High = NewFloatTexture(window, 4);
      Upload3D(faces->Low, this->Extent[0], this->Extent[1], this->Layers(), 4, {});
      Upload3D(faces->High, this->Extent[0], this->Extent[1], this->Layers(), 4, {});
    }
    for (auto* texture : { &this->Outputs, &this->Tally })
    {
      *texture = NewFloatTexture(window, 4);
      Upload3D(*texture, this->Extent[0], this->Extent[1], this->Layers(), 4, {});
    }
    this->Octants = NewFloatTexture(window, 4);
    Upload3D(this->Octants, 8 * this->Extent[0], this->Extent[1], this->Layers(), 4, {});
    this->Maxima = NewFloatTexture(window, 4);
    this->Maxima->Allocate2D(this->Extent[1], this->Layers(), 4, VTK_FLOAT);
    for (auto& texture : this->Atlas)
    {
      texture = NewFloatTexture(window, 4);
      if (!texture->Allocate2D(this->AtlasWidth, this->AtlasHeight, 4, VTK_FLOAT))
      {
        throw std::runtime_error("the OpenGL context refused the receiver atlas");
      }
      ThrowIfOutOfMemory("the receiver atlas (AtlasMemory)");
    }
    this->AtlasBuffer->SetContext(window);
    this->TargetBuffer->SetContext(window);
    this->MaximaBuffer->SetContext(window);
    this->TabulateSigmaFunctions();
    this->UploadFaceValues(context.Balance.Correction, this->Correction);
    this->UploadFaceValues(context.Balance.Coupling, this->Coupling);
    this->UploadFaceValues(context.Balance.MeanWeight, this->MeanWeight);
    if (this->CoarseLevels > 0)
    {
      this->UploadCoarseDepths();
    }
  }

  void LoadFaces(const std::vector<float>& faces) override
  {
    this->Window->MakeCurrent();
    this->UploadFaceValues(faces, this->Input);
    this->OctantsCurrent = false;
    if (this->CoarseLevels > 0)
    {
      this->InputFaces = faces;
    }
  }

  /// The device gathers the run of voxels from the first receiver to the last (the atlas holds
  /// runs of consecutive voxels): a process's share of a divided sweep exactly, the leaves of a
  /// hierarchy level with the voxels between them.
  void SetReceivers(const std::vector<std::size_t>& receivers) override
  {
    const std::size_t voxels = this->Context.TheMedium.GetNumberOfVoxels();
    this->First = receivers.empty() ? 0 : receivers.front();
    this->Last = receivers.empty() ? voxels : receivers.back() + 1;
  }

  bool Sweep(const std::function<bool(double)>& progress, globalcube::SweepTally& tally) override
  {
    this->Window->MakeCurrent();
    const PassState passes(this->Window);
    if (!this->OctantsCurrent)
    {
      this->Expand();
      if (this->CoarseLevels > 0)
      {
        this->ShowCoarse();
      }
      this->OctantsCurrent = true;
    }

    const std::size_t voxels = this->Context.TheMedium.GetNumberOfVoxels();
    if (this->Last - this->First < voxels)
    {
      // The tally of the voxels outside the run is not this sweep's.
      Upload3D(this->Tally, this->Extent[0], this->Extent[1], this->Layers(), 4,
        std::vector<float>(4 * voxels * this->Channels, 0.0f));
    }
    const std::size_t slice = static_cast<std::size_t>(this->Extent[0]) * this->Extent[1];
    bool finished = true;
    for (std::size_t begin = this->First; begin < this->Last && finished;)
    {
      const std::size_t sliceEnd = (begin / slice + 1) * slice;
      const std::size_t end = std::min({ sliceEnd, this->Last, begin + this->BatchCapacity });
      this->Project(begin, end);
      this->Reduce(begin, end);
      glFinish(); // honest progress: the batch is done, not only queued
      begin = end;
      finished = !progress ||
        progress(static_cast<double>(end - this->First) / (this->Last - this->First));
    }
    if (finished)
    {
      this->Converge(tally);
    }
    return finished;
  }

  void ChainFaces() override
  {
    std::swap(this->Input, this->Output);
    this->OctantsCurrent = false;
    this->InputFaces.clear();
  }

  void StoreFaces(std::vector<float>& faces) override
  {
    this->Window->MakeCurrent();
    this->DownloadFaces(this->Output, faces);
  }

  void StoreOutputs(globalcube::SweepOutputs& outputs) override
  {
    this->StoreFaces(outputs.Faces);
    std::vector<float> values;
    Download(this->Outputs, values);
    const std::size_t voxels = this->Context.TheMedium.GetNumberOfVoxels();
    const std::size_t count = voxels * this->Channels;
    outputs.Radiosity.resize(count);
    outputs.IncidentRadiation.resize(count);
    outputs.AbsorbedPowerDensity.resize(count);
    outputs.Emitted.resize(count);
    outputs.Absorbed.resize(count);
    const double volume = this->Context.TheMedium.GetVoxelVolume();
    for (std::size_t n = 0; n < voxels; ++n)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        const std::size_t texel = this->Texel(n, c);
        const std::size_t m = n * this->Channels + c;
        outputs.Radiosity[m] = values[4 * texel];
        outputs.IncidentRadiation[m] = values[4 * texel + 1];
        outputs.Emitted[m] = values[4 * texel + 2];
        outputs.Absorbed[m] = values[4 * texel + 3];
        outputs.AbsorbedPowerDensity[m] = static_cast<float>(values[4 * texel + 3] / volume);
      }
    }
    this->Context.Balance.EscapedPower(outputs.Faces, outputs.Escaped);
  }

  std::string GetDeviceDescription() const override { return "OpenGL: " + this->Description; }

private:
  int Layers() const { return this->Extent[2] * this->Channels; }

  /// Per face values ((voxel * FaceCount + face) * channels + channel) from @p source.
  void DownloadFaces(const FaceTextures& source, std::vector<float>& faces)
  {
    std::vector<float> low;
    std::vector<float> high;
    Download(source.Low, low);
    Download(source.High, high);
    const std::size_t voxels = this->Context.TheMedium.GetNumberOfVoxels();
    faces.resize(voxels * FaceCount * this->Channels);
    for (std::size_t n = 0; n < voxels; ++n)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        const std::size_t texel = this->Texel(n, c);
        for (int f = 0; f < FaceCount; ++f)
        {
          faces[(n * FaceCount + f) * this->Channels + c] =
            f < 4 ? low[texel * 4 + f] : high[texel * 4 + f - 4];
        }
      }
    }
  }

  /// Layers of level m's cells in the coarse textures: one block of its z slices per channel.
  int CoarseLayers(int m) const
  {
    return this->Context.Pyramid->GetLevel(m).Extent[2] * this->Channels;
  }

  /// The coarse levels' optical depths per axis and splits (coarseDepthTexture) and the levels'
  /// uniform values (LevelUniforms), once per run.
  void UploadCoarseDepths()
  {
    const globalcube::GatherPyramid& pyramid = *this->Context.Pyramid;
    const std::array<int, 3>& top = pyramid.GetLevel(1).Extent;
    this->CoarseFirstLayer.assign(1, 0);
    int layers = 0;
    for (int m = 1; m <= this->CoarseLevels; ++m)
    {
      this->CoarseFirstLayer.push_back(layers);
      layers += this->CoarseLayers(m);
    }
    std::vector<float> depths(static_cast<std::size_t>(top[0]) * top[1] * layers * 4, 0.0f);
    for (int m = 1; m <= this->CoarseLevels; ++m)
    {
      this->ForEachCoarseTexel(m,
        [&](std::size_t cell, int c, std::size_t texel)
        {
          const globalcube::GatherPyramid::Level& level = pyramid.GetLevel(m);
          for (int a = 0; a < 3; ++a)
          {
            depths[4 * texel + a] = level.Depth[(cell * 3 + a) * this->Channels + c];
          }
          depths[4 * texel + 3] = level.Split[cell] ? 1.0f : 0.0f;
        });
    }
    this->CoarseDepths = NewFloatTexture(this->Window, 4);
    Upload3D(this->CoarseDepths, top[0], top[1], layers, 4, depths);
    for (int m = 0; m <= this->CoarseLevels; ++m)
    {
      const globalcube::GatherPyramid::Level& level = pyramid.GetLevel(m);
      for (int a = 0; a < 3; ++a)
      {
        this->LevelUniforms.Size.push_back(static_cast<float>(level.Size[a]));
        this->LevelUniforms.Inverse.push_back(static_cast<float>(level.InverseSize[a]));
        this->LevelUniforms.Extent.push_back(level.Extent[a]);
      }
      this->LevelUniforms.Start.push_back(static_cast<float>(level.Start));
    }
    this->CoarseRadiances = NewFloatTexture(this->Window, 4);
    Upload3D(this->CoarseRadiances, 8 * top[0], top[1], layers, 4, {});
  }

  /// Calls @p visit(cell, c, texel) for every cell and channel of coarse level @p m with the
  /// cell's texel in the coarse depth texture (level 1's extent in x and y).
  template <class Visit>
  void ForEachCoarseTexel(int m, Visit&& visit) const
  {
    const globalcube::GatherPyramid& pyramid = *this->Context.Pyramid;
    const std::array<int, 3>& top = pyramid.GetLevel(1).Extent;
    const std::array<int, 3>& extent = pyramid.GetLevel(m).Extent;
    std::size_t cell = 0;
    for (int z = 0; z < extent[2]; ++z)
    {
      for (int y = 0; y < extent[1]; ++y)
      {
        for (int x = 0; x < extent[0]; ++x, ++cell)
        {
          for (int c = 0; c < this->Channels; ++c)
          {
            const std::size_t layer = this->CoarseFirstLayer[m] + z + c * extent[2];
            visit(cell, c, (layer * top[1] + y) * top[0] + x);
          }
        }
      }
    }
  }

  /// The coarse levels' radiances (coarseRadianceTexture) from the input faces as the gathers
  /// see them (TransportBalance::Show, GatherPyramid::Show), per octant as the octant texture
  /// holds the voxels' faces. The faces are read back only where a chained sweep made them.
  void ShowCoarse()
  {
    if (this->InputFaces.empty())
    {
      this->DownloadFaces(this->Input, this->InputFaces);
    }
    std::vector<float> shown;
    this->Context.Balance.Show(this->InputFaces, shown);
    std::vector<float>().swap(this->InputFaces);
    globalcube::GatherPyramid::Radiance radiance;
    this->Context.Pyramid->Show(shown.data(), radiance);
    std::vector<float> texels(static_cast<std::size_t>(this->CoarseRadiances->GetWidth()) *
        this->CoarseRadiances->GetHeight() * this->CoarseRadiances->GetDepth() * 4,
      0.0f);
    for (int m = 1; m <= this->CoarseLevels; ++m)
    {
      const std::vector<float>& values = radiance[static_cast<std::size_t>(m - 1)];
      this->ForEachCoarseTexel(m,
        [&](std::size_t cell, int c, std::size_t texel)
        {
          const float* face = values.data() + cell * FaceCount * this->Channels + c;
          // The depth texture's texel (x, y, layer) is (8 x + octant, y, layer) here.
          const std::size_t width = this->CoarseDepths->GetWidth();
          const std::size_t first = (texel / width) * 8 * width + 8 * (texel % width);
          for (int octant = 0; octant < 8; ++octant)
          {
            float* out = texels.data() + 4 * (first + octant);
            for (int a = 0; a < 3; ++a)
            {
              out[a] = face[(2 * a + ((octant >> a) & 1)) * this->Channels];
            }
          }
        });
    }
    Upload3D(this->CoarseRadiances, this->CoarseRadiances->GetWidth(),
      this->CoarseRadiances->GetHeight(), this->CoarseRadiances->GetDepth(), 4, texels);
  }

  /// The multi-level walk's textures and per-level values (MultiLevelRay.glsl).
  void SetCoarseUniforms(vtkShaderProgram* program)
  {
    const globalcube::GatherPyramid& pyramid = *this->Context.Pyramid;
    const int levels = this->CoarseLevels + 1;
    program->SetUniform3fv("levelSize", levels, this->LevelUniforms.Size.data());
    program->SetUniform3fv("levelInverse", levels, this->LevelUniforms.Inverse.data());
    program->SetUniform1iv("levelExtent", 3 * levels, this->LevelUniforms.Extent.data());
    program->SetUniform1fv("levelStart", levels, this->LevelUniforms.Start.data());
    program->SetUniform1iv("levelLayer", levels, this->CoarseFirstLayer.data());
    program->SetUniformf("grazingChord", static_cast<float>(pyramid.GetGrazingChord()));
    program->SetUniformf("onPlane", static_cast<float>(globalcube::GatherSchedule::OnPlane));
    this->Projection.Bind("coarseDepthTexture", this->CoarseDepths);
    this->Projection.Bind("coarseRadianceTexture", this->CoarseRadiances);
  }

  /// Per face values ((voxel * FaceCount + face) * channels + channel) into @p target, with the
  /// extinction beside faces 4 and 5.
  void UploadFaceValues(const std::vector<float>& values, FaceTextures& target)
  {
    const std::size_t voxels = this->Context.TheMedium.GetNumberOfVoxels();
    std::vector<float> low(voxels * this->Channels * 4);
    std::vector<float> high(voxels * this->Channels * 4);
    for (std::size_t n = 0; n < voxels; ++n)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        const std::size_t texel = this->Texel(n, c);
        for (int f = 0; f < FaceCount; ++f)
        {
          const float value = values[(n * FaceCount + f) * this->Channels + c];
          (f < 4 ? low[texel * 4 + f] : high[texel * 4 + f - 4]) = value;
        }
        high[texel * 4 + 2] = this->Context.TheMedium.Extinction[n * this->Channels + c];
      }
    }
    Upload3D(target.Low, this->Extent[0], this->Extent[1], this->Layers(), 4, low);
    Upload3D(target.High, this->Extent[0], this->Extent[1], this->Layers(), 4, high);
  }

  /// The texel of voxel n, channel c, in the per-voxel 3D textures.
  std::size_t Texel(std::size_t n, int c) const
  {
    const std::size_t slice = static_cast<std::size_t>(this->Extent[0]) * this->Extent[1];
    return n + static_cast<std::size_t>(c) * slice * this->Extent[2];
  }

  void PlanBatches(std::size_t atlasBytes)
  {
    const int maximum = GetInteger(GL_MAX_TEXTURE_SIZE);
    const std::size_t tileTexels = static_cast<std::size_t>(this->TileWidth) * this->TileHeight;
    const std::size_t texelBytes = AtlasTargets * 4 * sizeof(float);
    const std::size_t slice = static_cast<std::size_t>(this->Extent[0]) * this->Extent[1];
    const int columnsMax = maximum / this->TileWidth;
    const int rowsMax = maximum / this->TileHeight;
    std::size_t capacity = std::min<std::size_t>({ atlasBytes / (tileTexels * texelBytes), slice,
      static_cast<std::size_t>(columnsMax) * rowsMax });
    if (capacity < 1)
    {
      throw std::runtime_error("FrameBufferSize " + std::to_string(this->Resolution) +
        " needs a global cube of " + std::to_string(tileTexels * texelBytes / 1048576) +
        " MiB, more than the atlas memory or the texture size limit (" + std::to_string(maximum) +
        ") of this OpenGL context");
    }
    // A near-square atlas of whole tiles.
    const int columns = std::max(1,
      std::min(columnsMax,
        static_cast<int>(
          std::ceil(std::sqrt(capacity * double(this->TileHeight) / this->TileWidth)))));
    const int rows = static_cast<int>((capacity + columns - 1) / columns);
    this->TilesPerRow = columns;
    this->BatchCapacity = capacity;
    this->AtlasWidth = columns * this->TileWidth;
    this->AtlasHeight = rows * this->TileHeight;
  }

  void UploadTables()
  {
    const globalcube::CubeTables& tables = this->Context.Tables;
    const int pixels = tables.GetNumberOfPixels();
    std::vector<float> table(static_cast<std::size_t>(pixels) * 4 * PixelLayers, 0.0f);
    int longest = 1;
    for (int k = 0; k < pixels; ++k)
    {
      longest = std::max(longest, tables.GetTemplateLength(k));
    }
    std::vector<float> templates(static_cast<std::size_t>(pixels) * longest, 0.0f);
    for (int k = 0; k < pixels; ++k)
    {
      const globalcube::CubePixel& pixel = tables.GetPixel(k);
      const auto put = [&](int layer, double x, double y, double z, double w)
      {
        float* texel = table.data() + (static_cast<std::size_t>(layer) * pixels + k) * 4;
        texel[0] = static_cast<float>(x);
        texel[1] = static_cast<float>(y);
        texel[2] = static_cast<float>(z);
        texel[3] = static_cast<float>(w);
      };
      put(0, pixel.Direction[0], pixel.Direction[1], pixel.Direction[2], pixel.SolidAngle);
      put(1, pixel.ProjectedArea, pixel.MeanChord, tables.GetReceiverExit(k),
        tables.GetTemplateLength(k));
      put(2, pixel.ChordNode[0], pixel.ChordNode[1], pixel.ChordNode[2], pixel.ExitMask);
      put(3, pixel.ChordWeight[0], pixel.ChordWeight[1], pixel.ChordWeight[2], 0.0);
      put(4, pixel.FaceShare[0], pixel.FaceShare[1], pixel.FaceShare[2], 0.0);
      put(5, pixel.ReceivingFace[0], pixel.ReceivingFace[1], pixel.ReceivingFace[2], 0.0);
      put(6, pixel.SourceFace[0], pixel.SourceFace[1], pixel.SourceFace[2], 0.0);
      const globalcube::TraversalStep* steps = tables.GetTemplate(k);
      for (int s = 0; s < tables.GetTemplateLength(k); ++s)
      {
        // The crossed axes replace the chord's three lowest mantissa bits (a relative change
        // below 1e-6): one float per step.
        std::uint32_t bits;
        std::memcpy(&bits, &steps[s].Chord, sizeof(bits));
        bits = (bits & ~7u) | steps[s].AxisMask;
        std::memcpy(&templates[static_cast<std::size_t>(s) * pixels + k], &bits, sizeof(bits));
      }
    }
    this->PixelTable = NewFloatTexture(this->Window, 4);
    Upload3D(this->PixelTable, this->TileWidth, this->TileHeight, PixelLayers, 4, table);
    this->Templates = NewFloatTexture(this->Window, 1);
    Upload3D(this->Templates, this->TileWidth, this->TileHeight, longest, 1, templates);

    // Henyey-Greenstein levels around every asymmetry present (the shader interpolates between
    // the two levels around g; one more on each side absorbs float rounding of g / spacing).
    const std::vector<float>& anisotropy = this->Context.TheMedium.Anisotropy;
    const auto range = std::minmax_element(anisotropy.begin(), anisotropy.end());
    const double spacing = globalcube::PhaseTables::LevelSpacing;
    const int limit = static_cast<int>(std::lround(1.0 / spacing));
    this->PhaseFirstLevel =
      std::max(-limit, static_cast<int>(std::floor(*range.first / spacing)) - 1);
    const int last = std::min(limit, static_cast<int>(std::floor(*range.second / spacing)) + 2);
    const int levels = last - this->PhaseFirstLevel + 1;
    std::vector<float> phase(static_cast<std::size_t>(pixels) * 8 * levels, 0.0f);
    for (int l = 0; l < levels; ++l)
    {
      const int index = this->PhaseFirstLevel + l;
      if (index == 0 || (*range.first == 0.0f && *range.second == 0.0f))
      {
        continue; // the shader uses 1 for level 0; an isotropic scene reads no level
      }
      const std::vector<double> level = this->Context.Phase.GetLevel(index);
      for (int k = 0; k < pixels; ++k)
      {
        for (int f = 0; f < FaceCount; ++f)
        {
          const std::size_t layer = 2 * l + f / 4;
          phase[(layer * pixels + k) * 4 + f % 4] = static_cast<float>(level[k * FaceCount + f]);
        }
      }
    }
    this->Phase = NewFloatTexture(this->Window, 4);
    Upload3D(this->Phase, this->TileWidth, this->TileHeight, 2 * levels, 4, phase);
  }

  void UploadMedium()
  {
    const globalcube::Medium& medium = this->Context.TheMedium;
    const std::size_t voxels = medium.GetNumberOfVoxels();
    std::vector<float> material(voxels * this->Channels * 4);
    for (std::size_t n = 0; n < voxels; ++n)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        const std::size_t m = n * this->Channels + c;
        float* texel = material.data() + this->Texel(n, c) * 4;
        texel[0] = medium.Extinction[m];
        texel[1] = medium.Albedo[m];
        texel[2] = medium.Emission[m];
        texel[3] = medium.Anisotropy[m];
      }
    }
    this->Material = NewFloatTexture(this->Window, 4);
    Upload3D(this->Material, this->Extent[0], this->Extent[1], this->Layers(), 4, material);
  }

  void SetCommonUniforms(vtkShaderProgram* program, std::size_t begin, std::size_t end)
  {
    program->SetUniformi("extentX", this->Extent[0]);
    program->SetUniformi("extentY", this->Extent[1]);
    program->SetUniformi("extentZ", this->Extent[2]);
    program->SetUniformi("tileWidth", this->TileWidth);
    program->SetUniformi("tileHeight", this->TileHeight);
    program->SetUniformi("tilesPerRow", this->TilesPerRow);
    program->SetUniformi("batchStart", static_cast<int>(begin));
    program->SetUniformi("batchCount", static_cast<int>(end - begin));
  }

  /// Gather the global cubes of receivers [begin, end) into the atlas.
  void Project(std::size_t begin, std::size_t end)
  {
    vtkShaderProgram* program = this->Projection.Use();
    this->SetCommonUniforms(program, begin, end);
    const std::array<double, 3>& h = this->Context.TheMedium.GetSpacing();
    program->SetUniformf("thinSize", static_cast<float>(std::min({ h[0], h[1], h[2] })));
    program->SetUniformf("thickOpticalSize", globalcube::ThickOpticalSize);
    this->Projection.Bind("pixelTexture", this->PixelTable);
    this->Projection.Bind("octantTexture", this->Octants);
    this->Projection.Bind("templateTexture", this->Templates);
    if (this->CoarseLevels > 0)
    {
      this->SetCoarseUniforms(program);
    }
    this->AtlasBuffer->Bind();
    for (int t = 0; t < AtlasTargets; ++t)
    {
      this->AtlasBuffer->AddColorAttachment(t, this->Atlas[t]);
    }
    DrawBuffers(AtlasTargets);
    const int count = static_cast<int>(end - begin);
    const int rows = (count + this->TilesPerRow - 1) / this->TilesPerRow;
    this->Window->GetState()->vtkglViewport(
      0, 0, std::min(count, this->TilesPerRow) * this->TileWidth, rows * this->TileHeight);
    this->Projection.Draw();
  }

  /// The functions of each voxel's extinction (SigmaFS.glsl), once per run.
  void TabulateSigmaFunctions()
  {
    Pass tabulation(this->Window, PassSource(vtkGlobalCubeSigmaFS, this->Channels, true));
    for (auto& texture : this->SigmaFunctions)
    {
      texture = NewFloatTexture(this->Window, 4);
      Upload3D(texture, this->Extent[0], this->Extent[1], this->Layers(), 4, {});
    }
    const PassState passes(this->Window);
    this->TargetBuffer->Bind();
    for (int layer = 0; layer < this->Layers(); ++layer)
    {
      vtkShaderProgram* program = tabulation.Use();
      program->SetUniformi("layer", layer);
      program->SetUniformi("tileWidth", this->TileWidth);
      program->SetUniformi("tileHeight", this->TileHeight);
      program->SetUniformf(
        "voxelVolume", static_cast<float>(this->Context.TheMedium.GetVoxelVolume()));
      tabulation.Bind("pixelTexture", this->PixelTable);
      tabulation.Bind("materialTexture", this->Material);
      AttachLayers({ this->SigmaFunctions[0], this->SigmaFunctions[1], this->SigmaFunctions[2],
                     this->SigmaFunctions[3] },
        layer);
      this->Window->GetState()->vtkglViewport(0, 0, this->Extent[0], this->Extent[1]);
      tabulation.Draw();
    }
  }

  /// The faces each octant sees (ExpandFS.glsl), from the input faces as the transport balance
  /// shows them, layer by layer.
  void Expand()
  {
    this->TargetBuffer->Bind();
    for (int layer = 0; layer < this->Layers(); ++layer)
    {
      vtkShaderProgram* program = this->Expansion.Use();
      program->SetUniformi("layer", layer);
      this->Expansion.Bind("facesLowTexture", this->Input.Low);
      this->Expansion.Bind("facesHighTexture", this->Input.High);
      this->Expansion.Bind("correctionLowTexture", this->Correction.Low);
      this->Expansion.Bind("correctionHighTexture", this->Correction.High);
      this->Expansion.Bind("couplingLowTexture", this->Coupling.Low);
      this->Expansion.Bind("couplingHighTexture", this->Coupling.High);
      this->Expansion.Bind("meanWeightLowTexture", this->MeanWeight.Low);
      this->Expansion.Bind("meanWeightHighTexture", this->MeanWeight.High);
      AttachLayers({ this->Octants }, layer);
      this->Window->GetState()->vtkglViewport(0, 0, 8 * this->Extent[0], this->Extent[1]);
      this->Expansion.Draw();
    }
  }

  /// Update receivers [begin, end) (one z slice) from the atlas, channel by channel.
  void Reduce(std::size_t begin, std::size_t end)
  {
    const std::size_t slice = static_cast<std::size_t>(this->Extent[0]) * this->Extent[1];
    const int k = static_cast<int>(begin / slice);
    const int firstRow = static_cast<int>((begin % slice) / this->Extent[0]);
    const int lastRow = static_cast<int>(((end - 1) % slice) / this->Extent[0]);
    this->TargetBuffer->Bind();
    for (int c = 0; c < this->Channels; ++c)
    {
      vtkShaderProgram* program = this->Reduction.Use();
      this->SetCommonUniforms(program, begin, end);
      program->SetUniformi("channel", c);
      program->SetUniformi("slice", k);
      program->SetUniformf(
        "voxelVolume", static_cast<float>(this->Context.TheMedium.GetVoxelVolume()));
      program->SetUniformi("phaseFirstLevel", this->PhaseFirstLevel);
      program->SetUniform1fv("surfaceEscape", globalcube::HalfSpace::EscapeTableNodes,
        globalcube::HalfSpace::EscapeTable().data());
      program->SetUniformf(
        "phaseLevelSpacing", static_cast<float>(globalcube::PhaseTables::LevelSpacing));
      static const char* const atlasNames[AtlasTargets] = { "radianceAtlas", "faceAtlas0",
        "faceAtlas1", "faceAtlas2" };
      for (int t = 0; t < AtlasTargets; ++t)
      {
        this->Reduction.Bind(atlasNames[t], this->Atlas[t]);
      }
      this->Reduction.Bind("pixelTexture", this->PixelTable);
      this->Reduction.Bind("facesLowTexture", this->Input.Low);
      this->Reduction.Bind("facesHighTexture", this->Input.High);
      this->Reduction.Bind("materialTexture", this->Material);
      this->Reduction.Bind("phaseTexture", this->Phase);
      static const char* const sigmaNames[4] = { "sigmaTexture0", "sigmaTexture1", "sigmaTexture2",
        "sigmaTexture3" };
      for (int t = 0; t < 4; ++t)
      {
        this->Reduction.Bind(sigmaNames[t], this->SigmaFunctions[t]);
      }
      const unsigned int layer = static_cast<unsigned int>(k + c * this->Extent[2]);
      AttachLayers({ this->Output.Low, this->Output.High, this->Outputs, this->Tally }, layer);
      this->Window->GetState()->vtkglViewport(0, firstRow, this->Extent[0], lastRow - firstRow + 1);
      this->Reduction.Draw();
    }
  }

  /// The largest relative update and the voxel steps of the sweep, from a few read-back texels.
  void Converge(globalcube::SweepTally& tally)
  {
    vtkShaderProgram* program = this->Maximum.Use();
    program->SetUniformi("extentX", this->Extent[0]);
    program->SetUniformi("extentY", this->Extent[1]);
    this->Maximum.Bind("tallyTexture", this->Tally);
    this->MaximaBuffer->Bind();
    this->MaximaBuffer->AddColorAttachment(0, this->Maxima);
    DrawBuffers(1);
    this->Window->GetState()->vtkglViewport(0, 0, this->Extent[1], this->Layers());
    this->Maximum.Draw();
    std::vector<float> maxima;
    Download(this->Maxima, maxima);
    tally = globalcube::SweepTally();
    const std::size_t rows = static_cast<std::size_t>(this->Extent[1]);
    for (std::size_t row = 0; row < rows * this->Layers(); ++row)
    {
      tally.MaxUpdate = std::max<double>(tally.MaxUpdate, maxima[4 * row]);
      if (row < rows * this->Extent[2])
      {
        tally.VoxelSteps += maxima[4 * row + 1]; // every channel walks the same rays
      }
    }
    this->TallyIncident(tally);
  }

  /// The change of G over the voxels gathered, from the read-back outputs: a few bytes per voxel
  /// against the sweep's R x R rays per face.
  void TallyIncident(globalcube::SweepTally& tally)
  {
    std::vector<float> values;
    Download(this->Outputs, values);
    const std::size_t voxels = this->Context.TheMedium.GetNumberOfVoxels();
    const double volume = this->Context.TheMedium.GetVoxelVolume();
    this->SweptIncident.resize(voxels * this->Channels, 0.0f);
    for (std::size_t n = this->First; n < this->Last; ++n)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        float& before = this->SweptIncident[n * this->Channels + c];
        const float g = values[4 * this->Texel(n, c) + 1];
        tally.AddIncident(&before, &g, 1, volume);
        before = g;
      }
    }
  }

  vtkOpenGLRenderWindow* Window;
  const std::string Description;
  const globalcube::SweepContext Context;
  const std::array<int, 3> Extent;
  const int Channels;
  const int Resolution;
  const int TileWidth;
  const int TileHeight;
  /// Coarse levels of the multi-level gather (GatherPyramid), 0: single-level.
  const int CoarseLevels;
  Pass Projection;
  Pass Reduction;
  Pass Maximum;
  Pass Expansion;
  /// The voxels [First, Last) the sweeps gather (SetReceivers).
  std::size_t First = 0;
  std::size_t Last;
  bool OctantsCurrent = false;
  int TilesPerRow = 1;
  std::size_t BatchCapacity = 1;
  int AtlasWidth = 1;
  int AtlasHeight = 1;
  int PhaseFirstLevel = 0;
  vtkSmartPointer<vtkTextureObject> PixelTable;
  vtkSmartPointer<vtkTextureObject> Templates;
  vtkSmartPointer<vtkTextureObject> Phase;
  vtkSmartPointer<vtkTextureObject> Material;
  FaceTextures Input;
  FaceTextures Output;
  /// TransportBalance's Correction, Coupling and MeanWeight.
  FaceTextures Correction;
  FaceTextures Coupling;
  FaceTextures MeanWeight;
  vtkSmartPointer<vtkTextureObject> Outputs;
  /// G of the last sweep, per voxel and channel, for the next sweep's change (TallyIncident).
  std::vector<float> SweptIncident;
  vtkSmartPointer<vtkTextureObject> Tally;
  vtkSmartPointer<vtkTextureObject> Octants;
  /// The coarse levels (MultiLevelRay.glsl): per level its first layer, the depths and splits,
  /// the radiances per octant.
  std::vector<int> CoarseFirstLayer;
  /// Per level from the voxels up: its cells' size, the inverse, its extent (three per level),
  /// the distance at which a ray starts sampling it.
  struct
  {
    std::vector<float> Size;
    std::vector<float> Inverse;
    std::vector<int> Extent;
    std::vector<float> Start;
  } LevelUniforms;
  /// With coarse levels, the faces LoadFaces loaded until ShowCoarse has shown them (empty after
  /// ChainFaces: the device made them).
  std::vector<float> InputFaces;
  vtkSmartPointer<vtkTextureObject> CoarseDepths;
  vtkSmartPointer<vtkTextureObject> CoarseRadiances;
  std::array<vtkSmartPointer<vtkTextureObject>, 4> SigmaFunctions;
  vtkSmartPointer<vtkTextureObject> Maxima;
  std::array<vtkSmartPointer<vtkTextureObject>, AtlasTargets> Atlas;
  vtkNew<vtkOpenGLFramebufferObject> AtlasBuffer;
  /// Attachments changed per slice and channel with AttachLayer (VTK does not track them).
  vtkNew<vtkOpenGLFramebufferObject> TargetBuffer;
  vtkNew<vtkOpenGLFramebufferObject> MaximaBuffer;
};
} // namespace

vtkGlobalCubeOpenGLSweepBackend::vtkGlobalCubeOpenGLSweepBackend() = default;

vtkGlobalCubeOpenGLSweepBackend::~vtkGlobalCubeOpenGLSweepBackend() = default;

void vtkGlobalCubeOpenGLSweepBackend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AtlasMemory: " << this->AtlasMemory << " MiB\n";
}

std::string vtkGlobalCubeOpenGLSweepBackend::GetDeviceDescription() const
{
  return this->Window ? this->Description : "";
}

bool vtkGlobalCubeOpenGLSweepBackend::IsHardware() const
{
  return this->Window && this->Hardware;
}

bool vtkGlobalCubeOpenGLSweepBackend::MakeContext(std::string& error)
{
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> headless =
    vtkSmartPointer<vtkGlobalCubeOffscreenWindow>::Take(
      vtkGlobalCubeOffscreenWindow::NewHeadless(this->Device, 1, 1, &error));
  if (headless)
  {
    this->Window = headless;
    this->Hardware = headless->GetIsHardware();
    this->Description = std::string(headless->GetRendererDescription()) + " (headless EGL)";
    return true;
  }
  // EGL's context cannot be made current where the thread already holds another API's context
  // (glvnd allows one), as in the ParaView GUI: there a window of VTK's own factory, offscreen,
  // has a context of its own on the X display. Without a display VTK's X window would abort.
  const char* display = std::getenv("DISPLAY");
  Display* connection = display && *display ? XOpenDisplay(nullptr) : nullptr;
  if (!connection)
  {
    return false;
  }
  XCloseDisplay(connection);
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkOpenGLRenderWindow* openGL = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!openGL)
  {
    return false;
  }
  openGL->SetOffScreenRendering(1);
  openGL->SetSize(1, 1);
  openGL->Initialize();
  openGL->MakeCurrent();
  const GLubyte* renderer = openGL->IsCurrent() ? glGetString(GL_RENDERER) : nullptr;
  if (!renderer || !GLEW_VERSION_3_2)
  {
    error += "; VTK's offscreen window on the X display has no OpenGL 3.2 context either";
    return false;
  }
  const std::string name = reinterpret_cast<const char*>(renderer);
  const bool software = name.find("llvmpipe") != std::string::npos ||
    name.find("softpipe") != std::string::npos || name.find("Software") != std::string::npos;
  if ((this->Device == GPU && software) || (this->Device == SOFTWARE && !software))
  {
    error += "; the X display's OpenGL is " + name + ", not the " +
      (this->Device == GPU ? "GPU" : "software renderer") + " asked for (Device)";
    return false;
  }
  const auto text = [](GLenum which)
  {
    const GLubyte* value = glGetString(which);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
  };
  this->Window = openGL;
  this->Hardware = !software;
  this->Description = text(GL_VENDOR) + " | " + name + " | " + text(GL_VERSION) + " (" +
    openGL->GetClassName() + " offscreen, X display " + display + ")";
  return true;
}

std::string vtkGlobalCubeOpenGLSweepBackend::CheckSupport(
  const std::array<int, 3>& extent, int channels, int resolution)
{
  if (this->Window && this->WindowDevice != this->Device)
  {
    this->Window = nullptr;
  }
  if (!this->Window)
  {
    std::string error;
    if (!this->MakeContext(error))
    {
      return "no OpenGL context: " + error;
    }
    this->WindowDevice = this->Device;
  }
  this->Window->MakeCurrent();
  const int maximum3D = GetInteger(GL_MAX_3D_TEXTURE_SIZE);
  const int maximum2D = GetInteger(GL_MAX_TEXTURE_SIZE);
  if (GetInteger(GL_MAX_DRAW_BUFFERS) < AtlasTargets ||
    GetInteger(GL_MAX_COLOR_ATTACHMENTS) < AtlasTargets)
  {
    return "the OpenGL context has fewer than " + std::to_string(AtlasTargets) + " draw buffers";
  }
  if (GetInteger(GL_MAX_TEXTURE_IMAGE_UNITS) < TexturesPerPass)
  {
    return "the OpenGL context has fewer than " + std::to_string(TexturesPerPass) +
      " texture units";
  }
  if (!GLEW_ARB_shader_bit_encoding && !GLEW_VERSION_3_3)
  {
    return "the OpenGL context lacks GL_ARB_shader_bit_encoding";
  }
  // Mesa's llvmpipe ends a shader invocation after 65535 loop iterations in all; the reduction
  // loops twice over the 6 R^2 pixels, a ray over at most 3 x (nx + ny + nz) template steps.
  const int longest = extent[0] + extent[1] + extent[2];
  constexpr long long softwareLoopLimit = 65535;
  if (!this->Hardware &&
    (12LL * resolution * resolution >= softwareLoopLimit || 3LL * longest >= softwareLoopLimit))
  {
    return "FrameBufferSize " + std::to_string(resolution) + " or this grid is more than Mesa's " +
      "software renderer runs in one shader (65535 loop iterations: FrameBufferSize 73 at most)";
  }
  if (std::max({ 8 * extent[0], extent[1], extent[2] * channels, longest }) > maximum3D ||
    3 * resolution > maximum2D)
  {
    return "the grid (" + std::to_string(extent[0]) + " x " + std::to_string(extent[1]) + " x " +
      std::to_string(extent[2]) + ", " + std::to_string(channels) +
      " channels) or FrameBufferSize exceeds this OpenGL context's texture limits (3D " +
      std::to_string(maximum3D) + ", 2D " + std::to_string(maximum2D) + ")";
  }
  return "";
}

std::unique_ptr<globalcube::SweepOperator> vtkGlobalCubeOpenGLSweepBackend::CreateSweep(
  const globalcube::SweepContext& context)
{
  const std::string unsupported = this->CheckSupport(context.TheMedium.GetExtent(),
    context.TheMedium.GetNumberOfChannels(), context.Tables.GetResolution());
  if (!unsupported.empty())
  {
    throw std::runtime_error(unsupported);
  }
  return std::unique_ptr<globalcube::SweepOperator>(new GpuSweep(
    this->Window, this->Description, context, static_cast<std::size_t>(this->AtlasMemory) << 20));
}
