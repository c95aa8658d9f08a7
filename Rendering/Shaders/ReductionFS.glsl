// SPDX-License-Identifier: BSD-3-Clause
// Reduction and update pass: one fragment per receiver of the batch, for one channel. It applies
// the correction tables to the receiver's gathered tile -- solid angles, projected-area face
// shares, collision weights of the voxel's chord distribution, the Henyey-Greenstein face
// weights -- and updates the receiver's six faces with the cell model, exactly as
// CellModel::Update does on the CPU (see CellModel.h for the model).
// Outputs: 0: faces 0..3, 1: faces 4, 5 and the extinction, 2: radiosity, G, emitted power, absorbed power,
// 3: escaped power, relative update, voxel steps.

uniform sampler2D radianceAtlas;
uniform sampler2D faceAtlas0;
uniform sampler2D faceAtlas1;
uniform sampler2D faceAtlas2;
uniform sampler2D transmittanceAtlas;
uniform sampler3D materialTexture; // sigma_t, albedo, emission, anisotropy of channel c
uniform sampler3D phaseTexture;    // level l: faces 0..3 at layer 2l, faces 4, 5 at 2l + 1
uniform int channel;
uniform int slice;
uniform float voxelVolume;
uniform int phaseFirstLevel;
uniform int phaseLevels;
uniform float phaseLevelSpacing;

//VTK::Output::Dec

const float FourPi = 12.566370614359172;

/// (1 - <exp(-sigma s)>) / (sigma <s>) over the voxel's chord distribution along a pixel.
float ChordAbsorptionRatio(float sigma, vec3 nodes, vec3 weights, float meanChord)
{
  if (isinf(sigma))
  {
    return 0.0;
  }
  float ratio = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    float x = sigma * nodes[j];
    ratio += weights[j] * (x < 1e-8 ? nodes[j] * (1.0 - 0.5 * x) : OneMinusExpNegative(x) / sigma);
  }
  return ratio / meanChord;
}

float PhaseLevel(int index, ivec2 pixel, int face)
{
  if (index == 0)
  {
    return 1.0;
  }
  int layer = 2 * (index - phaseFirstLevel) + face / 4;
  return texelFetch(phaseTexture, ivec3(pixel, layer), 0)[face % 4];
}

/// The Henyey-Greenstein face weights of asymmetry g, linear between the tabulated levels.
float PhaseWeight(float g, ivec2 pixel, int face)
{
  float position = g / phaseLevelSpacing;
  int below = int(floor(position));
  float t = position - float(below);
  float value = PhaseLevel(below, pixel, face);
  return t == 0.0 ? value : (1.0 - t) * value + t * PhaseLevel(below + 1, pixel, face);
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

  vec4 material = texelFetch(materialTexture, ivec3(ijk.xy, ijk.z + channel * extent.z), 0);
  float sigma = material.x;
  float albedo = material.y;
  float emission = material.z;
  float anisotropy = material.w;
  bool opaque = isinf(sigma);
  bool anisotropic = anisotropy != 0.0;
  float previous[6];
  for (int f = 0; f < 6; ++f)
  {
    previous[f] = FaceValue(ijk, channel, f);
  }

  // The functions of sigma alone (CellModel's SigmaFunctions): face weights and P_u.
  float escapeSum = 0.0;
  float meanDenominator = 0.0;
  float centreOwnShare = 0.0;
  float faceDenominator[6];
  float facePower[6];
  for (int f = 0; f < 6; ++f)
  {
    faceDenominator[f] = 0.0;
    facePower[f] = 0.0;
  }
  for (int v = 0; v < tileHeight; ++v)
  {
    for (int u = 0; u < tileWidth; ++u)
    {
      ivec2 pixel = ivec2(u, v);
      vec4 direction = PixelTable(pixel, 0);
      vec4 lengths = PixelTable(pixel, 1);
      float solidAngle = direction.w;
      float ratio = ChordAbsorptionRatio(
        sigma, PixelTable(pixel, 2).xyz, PixelTable(pixel, 3).xyz, lengths.y);
      float meanWeight = solidAngle * (opaque ? lengths.x : voxelVolume * ratio);
      float powerWeight = solidAngle * (opaque ? lengths.x : sigma * voxelVolume * ratio);
      escapeSum += solidAngle * ratio;
      centreOwnShare += solidAngle * OneMinusExpNegative(sigma * lengths.z);
      meanDenominator += meanWeight;
      vec3 share = PixelTable(pixel, 4).xyz;
      ivec3 receiving = ivec3(PixelTable(pixel, 5).xyz);
      for (int a = 0; a < 3; ++a)
      {
        faceDenominator[receiving[a]] += meanWeight * share[a];
        facePower[receiving[a]] += powerWeight * share[a];
      }
    }
  }
  float uniformEscape = escapeSum / FourPi;

  // The gather: collision-weighted means of the incident light, per face and overall.
  float meanNumerator = 0.0;
  float collided = 0.0;
  float escaped = 0.0;
  float centreIncident = 0.0;
  float steps = 0.0;
  float faceNumerator[6];
  float scatteredNumerator[6];
  for (int f = 0; f < 6; ++f)
  {
    faceNumerator[f] = 0.0;
    scatteredNumerator[f] = 0.0;
  }
  for (int v = 0; v < tileHeight; ++v)
  {
    for (int u = 0; u < tileWidth; ++u)
    {
      ivec2 pixel = ivec2(u, v);
      ivec2 atlas = origin + pixel;
      vec4 direction = PixelTable(pixel, 0);
      vec4 lengths = PixelTable(pixel, 1);
      float solidAngle = direction.w;
      float ratio = ChordAbsorptionRatio(
        sigma, PixelTable(pixel, 2).xyz, PixelTable(pixel, 3).xyz, lengths.y);
      float meanWeight = solidAngle * (opaque ? lengths.x : voxelVolume * ratio);
      float powerWeight = solidAngle * (opaque ? lengths.x : sigma * voxelVolume * ratio);
      vec4 gathered = texelFetch(radianceAtlas, atlas, 0);
      float radiance = gathered[channel];
      steps += gathered.w;
      vec3 slots = vec3(texelFetch(faceAtlas0, atlas, 0)[channel],
        texelFetch(faceAtlas1, atlas, 0)[channel], texelFetch(faceAtlas2, atlas, 0)[channel]);
      centreIncident += solidAngle * ExpNegative(sigma * lengths.z) * radiance;
      vec3 share = PixelTable(pixel, 4).xyz;
      ivec3 receiving = ivec3(PixelTable(pixel, 5).xyz);
      float entering = 0.0;
      float leavingRadiance = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        int f = receiving[a];
        float faceRadiance = uniformEscape * radiance + (1.0 - uniformEscape) * slots[a];
        entering += share[a] * faceRadiance;
        faceNumerator[f] += meanWeight * share[a] * faceRadiance;
        leavingRadiance += share[a] * previous[f];
      }
      meanNumerator += meanWeight * entering;
      collided += powerWeight * entering;
      if (anisotropic && entering != 0.0)
      {
        float weights[6];
        float total = 0.0;
        for (int f = 0; f < 6; ++f)
        {
          weights[f] = PhaseWeight(anisotropy, pixel, f);
          total += faceDenominator[f] * weights[f];
        }
        float normalise = meanDenominator / total;
        for (int f = 0; f < 6; ++f)
        {
          scatteredNumerator[f] += meanWeight * entering * weights[f] * normalise;
        }
      }
      escaped += powerWeight * leavingRadiance * texelFetch(transmittanceAtlas, atlas, 0)[channel];
    }
  }

  float root = sqrt(max(0.0, 1.0 - albedo));
  float collisionEscape = uniformEscape + (1.0 - uniformEscape) * root / (2.0 * (1.0 + root));
  float denominator = 1.0 - albedo + albedo * collisionEscape;
  float gain = denominator > 0.0 ? 1.0 / denominator : 0.0;
  float reflectance = denominator > 0.0 ? albedo * collisionEscape / denominator : 1.0;
  float meanIncident = meanNumerator / meanDenominator;
  float emitted = gain * emission;

  float faces[6];
  float leaving = 0.0;
  float meanRadiance = 0.0;
  float emittingArea = 0.0;
  float emittingPower = 0.0;
  float update = 0.0;
  for (int f = 0; f < 6; ++f)
  {
    float faceIncident = faceNumerator[f] / faceDenominator[f];
    float scattered = anisotropic ? scatteredNumerator[f] / meanDenominator : meanIncident;
    float value = emitted +
      reflectance * (uniformEscape * scattered + (1.0 - uniformEscape) * faceIncident);
    faces[f] = value;
    leaving += value * facePower[f];
    meanRadiance += value * faceDenominator[f];
    emittingArea += faceDenominator[f];
    emittingPower += facePower[f];
    if (value > 0.0)
    {
      update = max(update, abs(value - previous[f]) / value);
    }
  }
  meanRadiance /= emittingArea;
  float emittedPower = opaque ? emitted * emittingPower : FourPi * sigma * emission * voxelVolume;

  gl_FragData[0] = vec4(faces[0], faces[1], faces[2], faces[3]);
  gl_FragData[1] = vec4(faces[4], faces[5], sigma, 0.0);
  gl_FragData[2] = vec4(meanRadiance, centreIncident + centreOwnShare * meanRadiance,
    emittedPower, emittedPower + collided - leaving);
  gl_FragData[3] = vec4(escaped, update, steps, 0.0);
}
