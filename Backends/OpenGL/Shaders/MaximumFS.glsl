// SPDX-License-Identifier: BSD-3-Clause
// Convergence pass: one fragment per row of each layer of the tally texture (y, z slice and
// channel), the largest relative face update and the sum of voxel steps along the row. Only these
// few values are read back after each sweep (and one loop of extentX iterations stays far below
// llvmpipe's limit of 65535 loop iterations per invocation).

uniform sampler3D tallyTexture;

//VTK::Output::Dec

void main()
{
  KeepQuadInputs();
  ivec2 row = ivec2(gl_FragCoord.xy); // (y, layer)
  float largest = 0.0;
  float steps = 0.0;
  for (int i = 0; i < extentX; ++i)
  {
    vec4 tally = texelFetch(tallyTexture, ivec3(i, row), 0);
    largest = max(largest, tally.x);
    steps += tally.y;
  }
  gl_FragData[0] = vec4(largest, steps, 0.0, 0.0);
}
