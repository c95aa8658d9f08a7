// SPDX-License-Identifier: BSD-3-Clause
// Projection pass: one fragment per pixel of every receiver's global cube in the atlas. The ray
// from the receiver's centre walks the pixel's traversal template (exact voxel traversal, the
// same crossings as the CPU backend) and composites the faces of the voxels it enters front to
// back; for an optically thick receiver the faces that face the pixel but do not see the ray are
// shaded with the neighbour's ray (CpuSweep.cxx, ShadeFaces). Outputs per pixel and channel:
// 0: gathered radiance (w: voxel steps), 1..3: the light entering receiving-face slot a,
// 4: transmittance to the grid boundary.

uniform sampler3D extinctionTexture;
uniform sampler3D templateTexture;
uniform float thinSize;

//VTK::Output::Dec

struct Ray
{
  float Radiance[CHANNELS];
  float Transmittance[CHANNELS];
  int Steps;
};

Ray Composite(ivec3 start, ivec2 pixel, ivec3 travel, vec3 faceShare, ivec3 sourceFace, int length)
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
    vec2 step = texelFetch(templateTexture, ivec3(pixel, s), 0).xy;
    int mask = int(step.y);
    ivec3 bits = ivec3(mask & 1, (mask >> 1) & 1, (mask >> 2) & 1);
    q += bits * travel;
    if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, extent)))
    {
      break;
    }
    ++ray.Steps;
    // The faces the ray enters by, weighted by their projected areas (eq. 30).
    vec3 share = vec3(bits) * faceShare;
    float total = share.x + share.y + share.z;
    share = total > 0.0 ? share / total : vec3(0.0);
    vec4 sigma = texelFetch(extinctionTexture, q, 0);
    bool blocked = true;
    for (int c = 0; c < CHANNELS; ++c)
    {
      float transmittance = ExpNegative(sigma[c] * step.x);
      float shown = share.x * FaceValue(q, c, sourceFace.x) +
        share.y * FaceValue(q, c, sourceFace.y) + share.z * FaceValue(q, c, sourceFace.z);
      ray.Radiance[c] += ray.Transmittance[c] * (1.0 - transmittance) * shown;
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

void main()
{
  KeepQuadInputs();
  ivec2 fragment = ivec2(gl_FragCoord.xy);
  ivec2 tileSize = ivec2(tileWidth, tileHeight);
  ivec2 tile = fragment / tileSize;
  ivec2 pixel = fragment - tile * tileSize;
  int receiver = tile.y * tilesPerRow + tile.x;
  if (receiver >= batchCount)
  {
    discard;
  }
  ivec3 extent = Extent();
  int n = batchStart + receiver;
  ivec3 ijk = ivec3(n % extent.x, (n / extent.x) % extent.y, n / (extent.x * extent.y));

  vec4 direction = PixelTable(pixel, 0);
  vec4 lengths = PixelTable(pixel, 1);
  int exitMask = int(PixelTable(pixel, 2).w);
  vec3 faceShare = PixelTable(pixel, 4).xyz;
  ivec3 sourceFace = ivec3(PixelTable(pixel, 6).xyz);
  ivec3 travel = ivec3(sign(direction.xyz));
  int length = int(lengths.w);
  float halfChord = lengths.z;

  Ray ray = Composite(ijk, pixel, travel, faceShare, sourceFace, length);
  int steps = ray.Steps;

  vec4 sigma = texelFetch(extinctionTexture, ijk, 0);
  bool thick[CHANNELS];
  bool anyThick = false;
  for (int c = 0; c < CHANNELS; ++c)
  {
    thick[c] = sigma[c] * thinSize >= 0.05;
    anyThick = anyThick || thick[c];
  }
  float slot[3 * CHANNELS];
  for (int a = 0; a < 3; ++a)
  {
    bool seesRay = !anyThick || (exitMask & (1 << a)) != 0 || faceShare[a] == 0.0;
    ivec3 neighbour = ijk;
    neighbour[a] += direction[a] > 0.0 ? 1 : -1;
    bool outside = neighbour[a] < 0 || neighbour[a] >= extent[a];
    if (seesRay || outside)
    {
      for (int c = 0; c < CHANNELS; ++c)
      {
        slot[a * CHANNELS + c] = seesRay ? ray.Radiance[c] : 0.0;
      }
      continue;
    }
    Ray beyond = Composite(neighbour, pixel, travel, faceShare, sourceFace, length);
    steps += beyond.Steps;
    vec4 sigmaBeyond = texelFetch(extinctionTexture, neighbour, 0);
    for (int c = 0; c < CHANNELS; ++c)
    {
      float through = ExpNegative(sigmaBeyond[c] * halfChord);
      float shown = FaceValue(neighbour, c, sourceFace[a]);
      slot[a * CHANNELS + c] =
        thick[c] ? shown * (1.0 - through) + through * beyond.Radiance[c] : ray.Radiance[c];
    }
  }

  gl_FragData[0] = Pack(ray.Radiance, float(steps));
  for (int a = 0; a < 3; ++a)
  {
    float values[CHANNELS];
    for (int c = 0; c < CHANNELS; ++c)
    {
      values[c] = slot[a * CHANNELS + c];
    }
    // gl_FragData needs constant indices for VTK's output substitution.
    if (a == 0)
    {
      gl_FragData[1] = Pack(values, 0.0);
    }
    else if (a == 1)
    {
      gl_FragData[2] = Pack(values, 0.0);
    }
    else
    {
      gl_FragData[3] = Pack(values, 0.0);
    }
  }
  gl_FragData[4] = Pack(ray.Transmittance, 0.0);
}
