// SPDX-License-Identifier: BSD-3-Clause
// The cell model's per-pixel weights (CellModel.cxx), shared by the reduction pass and the pass
// that tabulates the functions of a voxel's extinction (SigmaFS.glsl). Appended after
// GlobalCubeCommon.glsl.

uniform float voxelVolume;

const float FourPi = 12.566370614359172;

// Six per-face values are a vec4 (faces 0..3) and a vec2 (faces 4, 5), and the pixels are one
// flat loop: llvmpipe stops a shader invocation after 65535 loop iterations in total, so the only
// loop here is the one over the 6 R^2 pixels (R <= 73 there).
struct Faces
{
  vec4 Low;
  vec2 High;
};

Faces NoFaces()
{
  return Faces(vec4(0.0), vec2(0.0));
}

/// @p value on face @p face, zero on the others.
Faces OnFace(int face, float value)
{
  return Faces(value * vec4(equal(ivec4(face), ivec4(0, 1, 2, 3))),
    value * vec2(equal(ivec2(face), ivec2(4, 5))));
}

void Add(inout Faces sum, Faces term)
{
  sum.Low += term.Low;
  sum.High += term.High;
}

float Dot(Faces a, Faces b)
{
  return dot(a.Low, b.Low) + dot(a.High, b.High);
}

float Sum(Faces a)
{
  return a.Low.x + a.Low.y + a.Low.z + a.Low.w + a.High.x + a.High.y;
}

/// (1 - exp(-sigma s)) / sigma for one chord s (s itself as sigma -> 0).
float CollidedPerSigma(float sigma, float chord)
{
  float x = sigma * chord;
  return x < 1e-8 ? chord * (1.0 - 0.5 * x) : OneMinusExpNegative(x) / sigma;
}

/// (1 - <exp(-sigma s)>) / (sigma <s>) over the voxel's chord distribution along a pixel.
float ChordAbsorptionRatio(float sigma, vec3 nodes, vec3 weights, float meanChord)
{
  if (isinf(sigma))
  {
    return 0.0;
  }
  return (weights.x * CollidedPerSigma(sigma, nodes.x) + weights.y * CollidedPerSigma(sigma, nodes.y) +
           weights.z * CollidedPerSigma(sigma, nodes.z)) /
    meanChord;
}

/// The per-pixel tables a receiver's update reads.
struct Pixel
{
  ivec2 Position;
  float SolidAngle;
  float ProjectedArea;
  float HalfChord;
  float Ratio;
  float MeanWeight;
  float PowerWeight;
  vec3 Share;
  ivec3 Receiving;
};

Pixel ReadPixel(int k, float sigma, bool opaque)
{
  Pixel p;
  p.Position = ivec2(k % tileWidth, k / tileWidth);
  vec4 direction = PixelTable(p.Position, 0);
  vec4 lengths = PixelTable(p.Position, 1);
  p.SolidAngle = direction.w;
  p.ProjectedArea = lengths.x;
  p.HalfChord = lengths.z;
  p.Ratio = ChordAbsorptionRatio(
    sigma, PixelTable(p.Position, 2).xyz, PixelTable(p.Position, 3).xyz, lengths.y);
  p.MeanWeight = p.SolidAngle * (opaque ? lengths.x : voxelVolume * p.Ratio);
  p.PowerWeight = p.SolidAngle * (opaque ? lengths.x : sigma * voxelVolume * p.Ratio);
  p.Share = PixelTable(p.Position, 4).xyz;
  p.Receiving = ivec3(PixelTable(p.Position, 5).xyz);
  return p;
}

