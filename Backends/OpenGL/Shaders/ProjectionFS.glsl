// SPDX-License-Identifier: BSD-3-Clause
// Projection pass: one fragment per pixel of every receiver's global cube in the atlas. The ray
// from the receiver's centre walks the pixel's traversal template (exact voxel traversal, the
// same crossings as the CPU backend) and composites the faces of the voxels it enters front to
// back (with coarse levels, COARSE_LEVELS > 0: through the near field, and the coarse cells
// beyond, MultiLevelRay.glsl); for an optically thick receiver the faces that face the pixel but
// do not see the ray are shaded with the neighbour's ray (FaceSlots.h, CpuSweep.cxx). Outputs
// per pixel and channel:
// 0: gathered radiance (w: voxel steps), 1..3: the light entering receiving-face slot a.

uniform sampler3D octantTexture;  // see ExpandFS.glsl
uniform sampler3D templateTexture; // R32F: chord bits with the crossed axes in the low 3 bits
uniform float thinSize;
uniform float thickOpticalSize; // ThickOpticalSize (SweepOperator.h)

//VTK::Output::Dec

// One value per channel: a float, or a vec3 for RGB. (A loop over the channels would cost
// llvmpipe a loop per voxel step: docs/benchmarks.md, `bench backends`.)
#if CHANNELS == 3
#define Value vec3
#else
#define Value float
#endif

struct Ray
{
  Value Radiance;
  Value Transmittance;
  int Steps;
};

vec3 ExpNegative(vec3 x)
{
  return mix(exp(-x), vec3(0.0), isinf(x));
}

#if CHANNELS == 3
#define Flags bvec3
#else
#define Flags bool
#endif

bool Thick(float sigma)
{
  return sigma * thinSize >= thickOpticalSize;
}

bvec3 Thick(vec3 sigma)
{
  return greaterThanEqual(sigma * thinSize, vec3(thickOpticalSize));
}

bool Any(bool flag)
{
  return flag;
}

bool Any(bvec3 flags)
{
  return any(flags);
}

bool Blocked(float transmittance)
{
  return transmittance == 0.0;
}

bool Blocked(vec3 transmittance)
{
  return all(equal(transmittance, vec3(0.0)));
}

vec4 Pack(Value values, float w)
{
#if CHANNELS == 3
  return vec4(values, w);
#else
  return vec4(values, 0.0, 0.0, w);
#endif
}

/// The octant texel of voxel q in channel c: the faces looking back along each axis and sigma.
vec4 Seen(ivec3 q, int c, int octant)
{
  return texelFetch(octantTexture, ivec3(8 * q.x + octant, q.y, q.z + c * extentZ), 0);
}

/// What voxel q shows along the faces weighted by @p weights (per channel), and its extinction.
Value Shown(ivec3 q, int octant, vec3 weights, out Value sigma)
{
  vec4 seen0 = Seen(q, 0, octant);
#if CHANNELS == 3
  vec4 seen1 = Seen(q, 1, octant);
  vec4 seen2 = Seen(q, 2, octant);
  sigma = vec3(seen0.w, seen1.w, seen2.w);
  return vec3(dot(seen0.xyz, weights), dot(seen1.xyz, weights), dot(seen2.xyz, weights));
#else
  sigma = seen0.w;
  return dot(seen0.xyz, weights);
#endif
}

/// Composite a crossing of transmittance `through` that shows `shown`; true once the ray is
/// blocked in every channel.
bool CompositeThrough(Value through, Value shown, inout Ray ray)
{
  ray.Radiance += ray.Transmittance * (1.0 - through) * shown;
  ray.Transmittance *= through;
  return Blocked(ray.Transmittance);
}

/// The shares of the faces a ray of face shares `faceShare` enters a voxel by across the axes
/// `entered` (several through an edge or a corner), by projected area.
vec3 EnteredShare(vec3 faceShare, bvec3 entered)
{
  vec3 share = mix(vec3(0.0), faceShare, entered);
  float total = share.x + share.y + share.z;
  return total > 0.0 ? share / total : vec3(0.0);
}

/// Composite voxel q crossed with `chord`, entered through its faces weighted by `share`.
bool CompositeVoxel(ivec3 q, int octant, vec3 share, float chord, inout Ray ray)
{
  Value sigma;
  Value shown = Shown(q, octant, share, sigma);
  return CompositeThrough(ExpNegative(sigma * chord), shown, ray);
}

/// Per-pixel values every ray of the pixel uses.
struct PixelRay
{
  ivec2 Pixel;
  vec3 Direction;
  ivec3 Travel;
  vec3 FaceShare;
  int Octant;
  int ExitMask;
  int Length;
  float HalfChord;
};

//VTK::MultiLevelRay::Impl

/**
 * The ray of pixel p from the centre of voxel `start`: the template's voxels, front to back; with
 * coarse levels (a multi-level gather) the template's voxels through the near field, the voxel it
 * leaves the near field in cut there, and the coarse levels beyond (MultiLevelRay.glsl).
 */
Ray Composite(ivec3 start, PixelRay p)
{
  Ray ray;
  ray.Radiance = Value(0.0);
  ray.Transmittance = Value(1.0);
  ray.Steps = 0;
  ivec3 extent = Extent();
  ivec3 q = start;
#if COARSE_LEVELS > 0
  CoarseRay coarse = MakeCoarseRay(start, p.Direction, p.FaceShare, p.Octant);
  float nearField = NearFieldExit(coarse);
  float t = p.HalfChord; // the template's first chord starts where the ray leaves the receiver
  bool beyond = false;
#endif
  for (int s = 0; s < p.Length; ++s)
  {
    // A template step: the chord, with the axes crossed in the low three bits.
    uint encoded = floatBitsToUint(texelFetch(templateTexture, ivec3(p.Pixel, s), 0).x);
    float chord = uintBitsToFloat(encoded & ~7u);
    ivec3 bits = ivec3(uvec3(encoded) >> uvec3(0u, 1u, 2u)) & 1;
    q += bits * p.Travel;
    if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, extent)))
    {
      break;
    }
    ++ray.Steps;
    vec3 share = EnteredShare(p.FaceShare, notEqual(bits, ivec3(0)));
#if COARSE_LEVELS > 0
    if (t + chord >= nearField)
    {
      // The voxel the near field ends in, cut there; not composited (nor counted) where the cut
      // leaves it a grazing chord (GatherSchedule::GrazingChord).
      float rest = nearField - t;
      bool grazed = rest <= grazingChord;
      ray.Steps -= grazed ? 1 : 0;
      beyond = grazed || !CompositeVoxel(q, p.Octant, share, rest, ray);
      break;
    }
    t += chord;
#endif
    if (CompositeVoxel(q, p.Octant, share, chord, ray))
    {
      break;
    }
  }
#if COARSE_LEVELS > 0
  if (beyond)
  {
    CompositeCoarse(coarse, nearField, ray);
  }
#endif
  return ray;
}

/**
 * The light entering the receiver's face that faces the pixel across axis @p a (CpuSweep.cxx,
 * ShadeFaces) when that face does not see the pixel's ray: what reaches it past its neighbour
 * along the neighbour's own ray, through the neighbour's half chord, which shows the neighbour's
 * face that touches the receiver; nothing from beyond the grid. Channels that are not thick
 * keep the ray's value.
 */
vec4 ShadeFace(int a, ivec3 ijk, PixelRay p, Ray ray, Flags thick, inout int steps)
{
  ivec3 neighbour = ijk + ivec3(equal(ivec3(a), ivec3(0, 1, 2))) * p.Travel;
  if (any(lessThan(neighbour, ivec3(0))) || any(greaterThanEqual(neighbour, Extent())))
  {
    return Pack(Value(0.0), 0.0);
  }
  Ray beyond = Composite(neighbour, p);
  steps += beyond.Steps;
  Value sigma;
  Value shown = Shown(neighbour, p.Octant, vec3(equal(ivec3(a), ivec3(0, 1, 2))), sigma);
  Value through = ExpNegative(sigma * p.HalfChord);
  return Pack(mix(ray.Radiance, shown * (1.0 - through) + through * beyond.Radiance, thick), 0.0);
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
  p.Direction = direction.xyz;
  vec4 lengths = PixelTable(p.Pixel, 1);
  p.Travel = ivec3(sign(direction.xyz));
  p.ExitMask = int(PixelTable(p.Pixel, 2).w);
  p.FaceShare = PixelTable(p.Pixel, 4).xyz;
  ivec3 sourceFace = ivec3(PixelTable(p.Pixel, 6).xyz);
  p.Octant = (sourceFace.x & 1) | ((sourceFace.y & 1) << 1) | ((sourceFace.z & 1) << 2);
  p.Length = int(lengths.w);
  p.HalfChord = lengths.z;

  Ray ray = Composite(ijk, p);
  int steps = ray.Steps;

  // Channels optically thick enough for the faces to be shaded separately (1 - P_u above 2%).
  Value sigma;
  Shown(ijk, 0, vec3(0.0), sigma);
  Flags thick = Thick(sigma);

  // Every face facing the pixel sees the ray unless the receiver is thick and the face is not
  // one the ray leaves by. The two other axes of the exit face are visited by one loop, so that
  // the rays of neighbouring pixels (one SIMD group) march together.
  vec4 slots[3];
  slots[0] = slots[1] = slots[2] = Pack(ray.Radiance, 0.0);
  if (Any(thick))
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
  gl_FragData[0] = Pack(ray.Radiance, float(steps));
  gl_FragData[1] = slots[0];
  gl_FragData[2] = slots[1];
  gl_FragData[3] = slots[2];
}
