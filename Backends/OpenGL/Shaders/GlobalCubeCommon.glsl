// SPDX-License-Identifier: BSD-3-Clause
// Declarations shared by the global cube's passes (prepended to each pass by
// vtkGlobalCubeOpenGLSweepBackend). CHANNELS (1 or 3) is defined before this text.
//
// Pixel tables: a 3D texture of (3R, 2R, 7) texels; a pixel's tile position (u, v) is its index
// k = v * 3R + u in every table, and receiver tiles in the atlas use the same layout.
//   layer 0: direction xyz, solid angle      layer 1: projected area, mean chord, receiver
//   layer 2: chord nodes xyz, exit mask               half chord, template length
//   layer 3: chord weights xyz               layer 4: face shares xyz
//   layer 5: receiving faces xyz             layer 6: source faces xyz
// Face values: facesLow holds faces 0..3, facesHigh faces 4 and 5 and the extinction (z), of
// channel c at z + c * nz.

// vtkOpenGLQuadHelper's vertex shader passes texture coordinates; the passes address texels by
// gl_FragCoord, and KeepQuadInputs() consumes them so that the attribute stays in the program.
in vec2 texCoord;

void KeepQuadInputs()
{
  if (texCoord.x < -1.0)
  {
    discard;
  }
}

uniform sampler3D pixelTexture;
uniform sampler3D facesLowTexture;
uniform sampler3D facesHighTexture;
uniform int extentX;
uniform int extentY;
uniform int extentZ;
uniform int tileWidth;
uniform int tileHeight;
uniform int tilesPerRow;
uniform int batchStart;
uniform int batchCount;

ivec3 Extent()
{
  return ivec3(extentX, extentY, extentZ);
}

vec4 PixelTable(ivec2 pixel, int layer)
{
  return texelFetch(pixelTexture, ivec3(pixel, layer), 0);
}

/// Outgoing radiance of face `face` of voxel q in channel c.
float FaceValue(ivec3 q, int c, int face)
{
  ivec3 texel = ivec3(q.xy, q.z + c * extentZ);
  if (face < 4)
  {
    return texelFetch(facesLowTexture, texel, 0)[face];
  }
  return texelFetch(facesHighTexture, texel, 0)[face - 4];
}

/// 1 - exp(-x) for x >= 0 without the cancellation of the direct formula at small x.
float OneMinusExpNegative(float x)
{
  if (isinf(x))
  {
    return 1.0;
  }
  if (x < 0.1)
  {
    return x *
      (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0 - x / 720.0)))));
  }
  return 1.0 - exp(-x);
}

/// exp(-x) for x >= 0, x may be +infinity.
float ExpNegative(float x)
{
  return isinf(x) ? 0.0 : exp(-x);
}
