// SPDX-License-Identifier: BSD-3-Clause
// Extinction pass, once per run: for every voxel and channel, the sums of the cell model that
// depend on its extinction alone (CellModel's SigmaFunctions: the per-face collision weights and
// powers, their total, P_u and the receiver's own share of G), so that each sweep's reduction
// loops over the pixels once. Outputs: 0: face weights 0..3, 1: face weights 4, 5, their total,
// P_u, 2: face powers 0..3, 3: face powers 4, 5, the centre's own share.

uniform sampler3D materialTexture;
uniform int layer;

//VTK::Output::Dec

void main()
{
  KeepQuadInputs();
  float sigma = texelFetch(materialTexture, ivec3(ivec2(gl_FragCoord.xy), layer), 0).x;
  bool opaque = isinf(sigma);
  float escapeSum = 0.0;
  float meanDenominator = 0.0;
  float centreOwnShare = 0.0;
  Faces faceDenominator = NoFaces();
  Faces facePower = NoFaces();
  int pixels = tileWidth * tileHeight;
  for (int k = 0; k < pixels; ++k)
  {
    Pixel p = ReadPixel(k, sigma, opaque);
    escapeSum += p.SolidAngle * p.Ratio;
    centreOwnShare += p.SolidAngle * OneMinusExpNegative(sigma * p.HalfChord);
    meanDenominator += p.MeanWeight;
    Add(faceDenominator, OnFace(p.Receiving.x, p.MeanWeight * p.Share.x));
    Add(faceDenominator, OnFace(p.Receiving.y, p.MeanWeight * p.Share.y));
    Add(faceDenominator, OnFace(p.Receiving.z, p.MeanWeight * p.Share.z));
    Add(facePower, OnFace(p.Receiving.x, p.PowerWeight * p.Share.x));
    Add(facePower, OnFace(p.Receiving.y, p.PowerWeight * p.Share.y));
    Add(facePower, OnFace(p.Receiving.z, p.PowerWeight * p.Share.z));
  }
  gl_FragData[0] = faceDenominator.Low;
  gl_FragData[1] = vec4(faceDenominator.High, meanDenominator, escapeSum / FourPi);
  gl_FragData[2] = facePower.Low;
  gl_FragData[3] = vec4(facePower.High, centreOwnShare, 0.0);
}
