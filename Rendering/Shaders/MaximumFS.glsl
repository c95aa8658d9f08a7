// SPDX-License-Identifier: BSD-3-Clause
// Convergence pass: one fragment per layer of the tally texture (z slice and channel), the
// largest relative face update and the sum of voxel steps over the layer. Only these few values
// are read back after each sweep.

uniform sampler3D tallyTexture;

//VTK::Output::Dec

void main()
{
  KeepQuadInputs();
  int layer = int(gl_FragCoord.x);
  float largest = 0.0;
  float steps = 0.0;
  for (int j = 0; j < extentY; ++j)
  {
    for (int i = 0; i < extentX; ++i)
    {
      vec4 tally = texelFetch(tallyTexture, ivec3(i, j, layer), 0);
      largest = max(largest, tally.y);
      steps += tally.z;
    }
  }
  gl_FragData[0] = vec4(largest, steps, 0.0, 0.0);
}
