// SPDX-License-Identifier: BSD-3-Clause
// Reduction and update pass: one fragment per receiver of the batch, for one channel. It applies
// the correction tables to the receiver's gathered tile -- solid angles, projected-area face
// shares, collision weights of the voxel's chord distribution, the Henyey-Greenstein face
// weights -- and updates the receiver's six faces with the cell model, exactly as
// CellModel::Update does on the CPU (see CellModel.h for the model).
// Outputs: 0: faces 0..3, 1: faces 4, 5 and the extinction, 2: radiosity, G, emitted power,
// absorbed power, 3: relative update, voxel steps. Appended after
// GlobalCubeCommon.glsl and CellModel.glsl.

uniform sampler2D radianceAtlas;
uniform sampler2D faceAtlas0;
uniform sampler2D faceAtlas1;
uniform sampler2D faceAtlas2;
uniform sampler3D materialTexture; // sigma_t, albedo, emission, anisotropy of channel c
uniform sampler3D phaseTexture;    // level l: faces 0..3 at layer 2l, faces 4, 5 at 2l + 1
uniform sampler3D sigmaTexture0;   // the functions of sigma (SigmaFS.glsl)
uniform sampler3D sigmaTexture1;
uniform sampler3D sigmaTexture2;
uniform sampler3D sigmaTexture3;
uniform int channel;
uniform int slice;
uniform int phaseFirstLevel;
uniform float phaseLevelSpacing;
// The escape probability per collision at an opaque surface over sqrt(1 - albedo), at
// SURFACE_ESCAPE_NODES equal steps of sqrt(1 - albedo) from 0 to 1 (HalfSpace::EscapeTable).
uniform float surfaceEscape[SURFACE_ESCAPE_NODES];

//VTK::Output::Dec

/// The escape probability per collision of a half-space of @p albedo, interpolated as
/// HalfSpace::EscapeProbability does.
float SurfaceEscape(float albedo)
{
  float root = sqrt(max(0.0, 1.0 - albedo));
  float x = root * float(SURFACE_ESCAPE_NODES - 1);
  int i = min(int(x), SURFACE_ESCAPE_NODES - 2);
  return root * mix(surfaceEscape[i], surfaceEscape[i + 1], x - float(i));
}

/// The Henyey-Greenstein face weights of level @p index (1 everywhere at level 0).
Faces PhaseLevel(int index, ivec2 pixel)
{
  if (index == 0)
  {
    return Faces(vec4(1.0), vec2(1.0));
  }
  int layer = 2 * (index - phaseFirstLevel);
  return Faces(texelFetch(phaseTexture, ivec3(pixel, layer), 0),
    texelFetch(phaseTexture, ivec3(pixel, layer + 1), 0).xy);
}

/// The face weights of asymmetry g, linear between the tabulated levels.
Faces PhaseWeights(float g, ivec2 pixel)
{
  float position = g / phaseLevelSpacing;
  int below = int(floor(position));
  float t = position - float(below);
  Faces value = PhaseLevel(below, pixel);
  if (t == 0.0)
  {
    return value;
  }
  Faces above = PhaseLevel(below + 1, pixel);
  return Faces(mix(value.Low, above.Low, t), mix(value.High, above.High, t));
}

void main()
{
  KeepQuadInputs();
  ivec3 extent = Extent();
  ivec3 ijk = ivec3(ivec2(gl_FragCoord.xy), slice);
  int n = ijk.x + extent.x * (ijk.y + extent.y * ijk.z);
  int receiver = n - batchStart;
  if (receiver < 0 || receiver >= batchCount)
  {
    discard;
  }
  ivec2 tileSize = ivec2(tileWidth, tileHeight);
  ivec2 origin = ivec2(receiver % tilesPerRow, receiver / tilesPerRow) * tileSize;
  int pixels = tileWidth * tileHeight;

  vec4 material = texelFetch(materialTexture, ivec3(ijk.xy, ijk.z + channel * extent.z), 0);
  float sigma = material.x;
  float albedo = material.y;
  float emission = material.z;
  float anisotropy = material.w;
  bool opaque = isinf(sigma);
  bool anisotropic = anisotropy != 0.0;
  ivec3 texel = ivec3(ijk.xy, ijk.z + channel * extent.z);
  Faces previous = Faces(
    texelFetch(facesLowTexture, texel, 0), texelFetch(facesHighTexture, texel, 0).xy);

  // The functions of sigma alone (tabulated once per run by SigmaFS.glsl).
  vec4 weights1 = texelFetch(sigmaTexture1, texel, 0);
  vec4 powers1 = texelFetch(sigmaTexture3, texel, 0);
  Faces faceDenominator = Faces(texelFetch(sigmaTexture0, texel, 0), weights1.xy);
  Faces facePower = Faces(texelFetch(sigmaTexture2, texel, 0), powers1.xy);
  float meanDenominator = weights1.z;
  float uniformEscape = weights1.w;
  float centreOwnShare = powers1.z;

  // The gather: collision-weighted means of the incident light, per face and overall.
  float meanNumerator = 0.0;
  float collided = 0.0;
  float centreIncident = 0.0;
  float steps = 0.0;
  Faces faceNumerator = NoFaces();
  Faces scatteredNumerator = NoFaces();
  for (int k = 0; k < pixels; ++k)
  {
    Pixel p = ReadPixel(k, sigma, opaque);
    ivec2 atlas = origin + p.Position;
    vec4 gathered = texelFetch(radianceAtlas, atlas, 0);
    float radiance = gathered[channel];
    steps += gathered.w;
    // Light uniformly collided (P_u) is what the centre ray saw; light collided at a face is what
    // reaches that face past its neighbour.
    vec3 faceRadiance = uniformEscape * radiance +
      (1.0 - uniformEscape) *
        vec3(texelFetch(faceAtlas0, atlas, 0)[channel], texelFetch(faceAtlas1, atlas, 0)[channel],
          texelFetch(faceAtlas2, atlas, 0)[channel]);
    centreIncident += p.SolidAngle * ExpNegative(sigma * p.HalfChord) * radiance;
    float entering = dot(p.Share, faceRadiance);
    vec3 weighted = p.MeanWeight * p.Share * faceRadiance;
    Add(faceNumerator, OnFace(p.Receiving.x, weighted.x));
    Add(faceNumerator, OnFace(p.Receiving.y, weighted.y));
    Add(faceNumerator, OnFace(p.Receiving.z, weighted.z));
    meanNumerator += p.MeanWeight * entering;
    collided += p.PowerWeight * entering;
    if (anisotropic && entering != 0.0)
    {
      // The phase function's share of this pixel's light per face, renormalised so that the
      // scattered power is exactly the collided power for this voxel's own face weights.
      Faces weights = PhaseWeights(anisotropy, p.Position);
      float scale = p.MeanWeight * entering * meanDenominator / Dot(faceDenominator, weights);
      scatteredNumerator.Low += scale * weights.Low;
      scatteredNumerator.High += scale * weights.High;
    }
  }

  float collisionEscape = uniformEscape + (1.0 - uniformEscape) * SurfaceEscape(albedo);
  float denominator = 1.0 - albedo + albedo * collisionEscape;
  float gain = denominator > 0.0 ? 1.0 / denominator : 0.0;
  float reflectance = denominator > 0.0 ? albedo * collisionEscape / denominator : 1.0;
  float meanIncident = meanNumerator / meanDenominator;
  float emitted = gain * emission;

  Faces scattered = anisotropic
    ? Faces(scatteredNumerator.Low / meanDenominator, scatteredNumerator.High / meanDenominator)
    : Faces(vec4(meanIncident), vec2(meanIncident));
  Faces faces = Faces(emitted +
      reflectance *
        (uniformEscape * scattered.Low +
          (1.0 - uniformEscape) * faceNumerator.Low / faceDenominator.Low),
    emitted +
      reflectance *
        (uniformEscape * scattered.High +
          (1.0 - uniformEscape) * faceNumerator.High / faceDenominator.High));
  float leaving = Dot(faces, facePower);
  float meanRadiance = Dot(faces, faceDenominator) / Sum(faceDenominator);
  // The largest relative change of a face with a positive value.
  vec4 changeLow = mix(vec4(0.0), abs(faces.Low - previous.Low) / faces.Low,
    greaterThan(faces.Low, vec4(0.0)));
  vec2 changeHigh = mix(vec2(0.0), abs(faces.High - previous.High) / faces.High,
    greaterThan(faces.High, vec2(0.0)));
  float update = max(max(max(changeLow.x, changeLow.y), max(changeLow.z, changeLow.w)),
    max(changeHigh.x, changeHigh.y));
  float emittedPower = opaque ? emitted * Sum(facePower) : FourPi * sigma * emission * voxelVolume;

  gl_FragData[0] = faces.Low;
  gl_FragData[1] = vec4(faces.High, sigma, 0.0);
  gl_FragData[2] = vec4(meanRadiance, centreIncident + centreOwnShare * meanRadiance,
    emittedPower, emittedPower + collided - leaving);
  gl_FragData[3] = vec4(update, steps, 0.0, 0.0);
}
