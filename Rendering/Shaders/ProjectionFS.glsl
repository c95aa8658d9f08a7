// SPDX-License-Identifier: BSD-3-Clause
// Projection pass: one fragment per pixel of every receiver's global cube in the atlas. The ray
// from the receiver's centre walks the pixel's traversal template (exact voxel traversal, the
// same crossings as the CPU backend) and composites the faces of the voxels it enters front to
// back; for an optically thick receiver the faces that face the pixel but do not see the ray are
// shaded with the neighbour's ray (CpuSweep.cxx, ShadeFaces). Outputs per pixel and channel:
// 0: gathered radiance (w: voxel steps), 1..3: the light entering receiving-face slot a,
// 4: transmittance to the grid boundary.

uniform sampler3D octantTexture;  // see ExpandFS.glsl
uniform sampler3D templateTexture; // R32F: chord bits with the crossed axes in the low 3 bits
uniform float thinSize;

//VTK::Output::Dec

struct Ray
{
  float Radiance[CHANNELS];
  float Transmittance[CHANNELS];
  int Steps;
};

/// The octant texel of voxel q in channel c: the faces looking back along each axis and sigma.
vec4 Seen(ivec3 q, int c, int octant)
{
  return texelFetch(octantTexture, ivec3(8 * q.x + octant, q.y, q.z + c * extentZ), 0);
}

Ray Composite(ivec3 start, ivec2 pixel, ivec3 travel, vec3 faceShare, int octant, int length)
{
  Ray ray;
  for (int c = 0; c < CHANNELS; ++c)
  {
    ray.Radiance[c] = 0.0;
    ray.Transmittance[c] = 1.0;
  }
  ray.Steps = 0;
  ivec3 extent = Extent();
  ivec3 q = start;
  for (int s = 0; s < length; ++s)
  {
    // A template step: the chord, with the axes crossed in the low three bits.
    uint encoded = floatBitsToUint(texelFetch(templateTexture, ivec3(pixel, s), 0).x);
    float chord = uintBitsToFloat(encoded & ~7u);
    ivec3 bits = ivec3(uvec3(encoded) >> uvec3(0u, 1u, 2u)) & 1;
    q += bits * travel;
    if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, extent)))
    {
      break;
    }
    ++ray.Steps;
    // The faces the ray enters by (several through an edge or corner), by projected area.
    vec3 share = vec3(bits) * faceShare;
    share /= share.x + share.y + share.z;
    bool blocked = true;
    for (int c = 0; c < CHANNELS; ++c)
    {
      vec4 seen = Seen(q, c, octant);
      float transmittance = ExpNegative(seen.w * chord);
      ray.Radiance[c] += ray.Transmittance[c] * (1.0 - transmittance) * dot(seen.xyz, share);
      ray.Transmittance[c] *= transmittance;
      blocked = blocked && ray.Transmittance[c] == 0.0;
    }
    if (blocked)
    {
      break;
    }
  }
  return ray;
}

vec4 Pack(float values[CHANNELS], float w)
{
#if CHANNELS == 3
  return vec4(values[0], values[1], values[2], w);
#else
  return vec4(values[0], 0.0, 0.0, w);
#endif
}

/// Per-pixel values every ray of the pixel uses.
struct PixelRay
{
  ivec2 Pixel;
  ivec3 Travel;
  vec3 FaceShare;
  int Octant;
  int ExitMask;
  int Length;
  float HalfChord;
};

/**
 * The light entering the receiver's face that faces the pixel across axis @p a (CpuSweep.cxx,
 * ShadeFaces) when that face does not see the pixel's ray: what reaches it past its neighbour
 * along the neighbour's own ray, through the neighbour's half chord, which shows the neighbour's
 * face that touches the receiver; nothing from beyond the grid.
 */
vec4 ShadeFace(int a, ivec3 ijk, PixelRay p, Ray ray, bool thick[CHANNELS], inout int steps)
{
  float values[CHANNELS];
  ivec3 step = ivec3(equal(ivec3(a), ivec3(0, 1, 2))) * p.Travel;
  ivec3 neighbour = ijk + step;
  if (any(lessThan(neighbour, ivec3(0))) || any(greaterThanEqual(neighbour, Extent())))
  {
    for (int c = 0; c < CHANNELS; ++c)
    {
      values[c] = 0.0;
    }
    return Pack(values, 0.0);
  }
  Ray beyond = Composite(neighbour, p.Pixel, p.Travel, p.FaceShare, p.Octant, p.Length);
  steps += beyond.Steps;
  vec3 touching = vec3(equal(ivec3(a), ivec3(0, 1, 2)));
  for (int c = 0; c < CHANNELS; ++c)
  {
    vec4 seen = Seen(neighbour, c, p.Octant);
    float through = ExpNegative(seen.w * p.HalfChord);
    values[c] = thick[c] ? dot(seen.xyz, touching) * (1.0 - through) + through * beyond.Radiance[c]
                         : ray.Radiance[c];
  }
  return Pack(values, 0.0);
}

void main()
{
  KeepQuadInputs();
  ivec2 fragment = ivec2(gl_FragCoord.xy);
  ivec2 tileSize = ivec2(tileWidth, tileHeight);
  ivec2 tile = fragment / tileSize;
  int receiver = tile.y * tilesPerRow + tile.x;
  if (receiver >= batchCount)
  {
    discard;
  }
  ivec3 extent = Extent();
  int n = batchStart + receiver;
  ivec3 ijk = ivec3(n % extent.x, (n / extent.x) % extent.y, n / (extent.x * extent.y));

  PixelRay p;
  p.Pixel = fragment - tile * tileSize;
  vec4 direction = PixelTable(p.Pixel, 0);
  vec4 lengths = PixelTable(p.Pixel, 1);
  p.Travel = ivec3(sign(direction.xyz));
  p.ExitMask = int(PixelTable(p.Pixel, 2).w);
  p.FaceShare = PixelTable(p.Pixel, 4).xyz;
  ivec3 sourceFace = ivec3(PixelTable(p.Pixel, 6).xyz);
  p.Octant = (sourceFace.x & 1) | ((sourceFace.y & 1) << 1) | ((sourceFace.z & 1) << 2);
  p.Length = int(lengths.w);
  p.HalfChord = lengths.z;

  Ray ray = Composite(ijk, p.Pixel, p.Travel, p.FaceShare, p.Octant, p.Length);
  int steps = ray.Steps;

  bool thick[CHANNELS];
  bool anyThick = false;
  for (int c = 0; c < CHANNELS; ++c)
  {
    float sigma = Seen(ijk, c, 0).w;
    thick[c] = sigma * thinSize >= 0.05;
    anyThick = anyThick || thick[c];
  }
  // Every face facing the pixel sees the ray unless the receiver is thick and the face is not
  // one the ray leaves by. The two other axes of the exit face are visited by one loop, so that
  // the rays of neighbouring pixels (one SIMD group) march together.
  vec4 slots[3];
  slots[0] = slots[1] = slots[2] = Pack(ray.Radiance, 0.0);
  if (anyThick)
  {
    int exitAxis = (p.ExitMask & 1) != 0 ? 0 : ((p.ExitMask & 2) != 0 ? 1 : 2);
    for (int i = 1; i <= 2; ++i)
    {
      int a = (exitAxis + i) % 3;
      if ((p.ExitMask & (1 << a)) == 0 && p.FaceShare[a] != 0.0)
      {
        vec4 shaded = ShadeFace(a, ijk, p, ray, thick, steps);
        slots[0] = a == 0 ? shaded : slots[0];
        slots[1] = a == 1 ? shaded : slots[1];
        slots[2] = a == 2 ? shaded : slots[2];
      }
    }
  }
  gl_FragData[1] = slots[0];
  gl_FragData[2] = slots[1];
  gl_FragData[3] = slots[2];
  gl_FragData[0] = Pack(ray.Radiance, float(steps));
  gl_FragData[4] = Pack(ray.Transmittance, 0.0);
}
