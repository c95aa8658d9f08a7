// SPDX-License-Identifier: BSD-3-Clause
// Expansion pass: before a sweep, the faces each direction octant sees, so that the projection
// reads one texel per voxel step. A ray travelling in octant o (bit a set: negative along axis a)
// sees voxel q's faces 2a + bit a, one per axis; texel (8 q.x + o, q.y, layer) of the octant
// texture holds those three faces as the gathers see them (TransportBalance::Show: each face
// corrected, plus its coupling to the voxel's power-weighted mean face) and the extinction.

uniform sampler3D correctionLowTexture;
uniform sampler3D correctionHighTexture;
uniform sampler3D couplingLowTexture;
uniform sampler3D couplingHighTexture;
uniform sampler3D meanWeightLowTexture;
uniform sampler3D meanWeightHighTexture;
uniform int layer;

//VTK::Output::Dec

void main()
{
  KeepQuadInputs();
  ivec2 fragment = ivec2(gl_FragCoord.xy);
  int octant = fragment.x % 8;
  ivec3 texel = ivec3(fragment.x / 8, fragment.y, layer);
  vec4 faces = texelFetch(facesLowTexture, texel, 0);
  vec4 high = texelFetch(facesHighTexture, texel, 0);
  float mean = dot(faces, texelFetch(meanWeightLowTexture, texel, 0)) +
    dot(high.xy, texelFetch(meanWeightHighTexture, texel, 0).xy);
  vec4 low = faces * texelFetch(correctionLowTexture, texel, 0) +
    texelFetch(couplingLowTexture, texel, 0) * mean;
  high.xy = high.xy * texelFetch(correctionHighTexture, texel, 0).xy +
    texelFetch(couplingHighTexture, texel, 0).xy * mean;
  gl_FragData[0] = vec4((octant & 1) != 0 ? low.y : low.x, (octant & 2) != 0 ? low.w : low.z,
    (octant & 4) != 0 ? high.y : high.x, high.z);
}
