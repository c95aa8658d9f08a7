//VTK::System::Dec
// The raw ray-march limit of a context: every fragment marches `steps` voxels of a float 3D
// texture along a fixed direction and composites them front to back, nothing else. `bench
// backends` gives the OpenGL backend's voxel steps per second as a fraction of this.

uniform sampler3D volumeTexture;
uniform int steps;
uniform int size;

// vtkOpenGLQuadHelper's texture coordinate: read, so that the program keeps the attribute.
in vec2 texCoord;

//VTK::Output::Dec

void main()
{
  if (texCoord.x < -1.0)
  {
    discard;
  }
  ivec2 fragment = ivec2(gl_FragCoord.xy);
  // Start points spread over the volume, directions varied per fragment.
  vec3 position = vec3(fragment.x % size, fragment.y % size, (fragment.x + fragment.y) % size) + 0.5;
  vec3 direction = normalize(vec3(1.0, float(fragment.x % 7) / 7.0, float(fragment.y % 5) / 5.0));
  float radiance = 0.0;
  float transmittance = 1.0;
  for (int s = 0; s < steps; ++s)
  {
    ivec3 voxel = ivec3(mod(position, float(size)));
    float sigma = texelFetch(volumeTexture, voxel, 0).r;
    float through = exp(-sigma);
    radiance += transmittance * (1.0 - through) * sigma;
    transmittance *= through;
    position += direction;
  }
  gl_FragData[0] = vec4(radiance, transmittance, 0.0, 1.0);
}
