/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * globalcube-egl-report: what EGL offers a headless program on this machine, in the order the
 * globalcube command looks at it (vtkGlobalCubeOffscreenWindow): the devices of EGL's device
 * platform (EGL_EXT_device_enumeration), each with its EGL vendor and version and the OpenGL
 * vendor, renderer and version of a 3.2 core context on it, and Mesa's surfaceless platform.
 * The device `--device gpu` takes is the first one that is not Mesa's software device.
 *
 * Output: one "key: value" line each; the last line is
 *   chosen: gpu <n> | software | none
 * Exit status 0 when a context could be made on some display, 1 when none could.
 */
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <stdio.h>
#include <string.h>

#ifndef EGL_DRM_RENDER_NODE_FILE_EXT
#define EGL_DRM_RENDER_NODE_FILE_EXT 0x3377
#endif

#define GL_VENDOR 0x1F00
#define GL_RENDERER 0x1F01
#define GL_VERSION 0x1F02
typedef const unsigned char* (*GetStringProc)(unsigned int);

static int has_extension(const char* list, const char* name)
{
  size_t length = strlen(name);
  const char* p;
  if (!list)
  {
    return 0;
  }
  for (p = strstr(list, name); p; p = strstr(p + 1, name))
  {
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0'))
    {
      return 1;
    }
  }
  return 0;
}

static const char* text(const char* value)
{
  return value ? value : "(none)";
}

/* Initialise @p display, print its EGL and OpenGL strings under @p prefix; 1 when a context was
 * made current. */
static int report_display(const char* prefix, EGLDisplay display)
{
  EGLint major = 0, minor = 0, configs = 0;
  EGLConfig config = NULL;
  EGLContext context;
  EGLSurface surface = EGL_NO_SURFACE;
  int made = 0;
  const EGLint config_attributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24, EGL_NONE };
  const EGLint context_attributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION,
    2, EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  const EGLint pbuffer_attributes[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };

  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
  {
    printf("%s egl: eglInitialize failed (0x%x)\n", prefix, (unsigned)eglGetError());
    return 0;
  }
  printf("%s egl vendor: %s\n", prefix, text(eglQueryString(display, EGL_VENDOR)));
  printf("%s egl version: %s\n", prefix, text(eglQueryString(display, EGL_VERSION)));
  if (!eglBindAPI(EGL_OPENGL_API) ||
    !eglChooseConfig(display, config_attributes, &config, 1, &configs) || configs < 1)
  {
    printf("%s opengl: no desktop OpenGL RGBA8 + depth24 configuration\n", prefix);
    return 0;
  }
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT)
  {
    printf("%s opengl: no OpenGL 3.2 core context (0x%x)\n", prefix, (unsigned)eglGetError());
    return 0;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
  {
    surface = eglCreatePbufferSurface(display, config, pbuffer_attributes);
    if (surface == EGL_NO_SURFACE || !eglMakeCurrent(display, surface, surface, context))
    {
      printf("%s opengl: eglMakeCurrent failed (0x%x)\n", prefix, (unsigned)eglGetError());
      eglDestroyContext(display, context);
      return 0;
    }
  }
  {
    GetStringProc get_string = (GetStringProc)eglGetProcAddress("glGetString");
    if (get_string)
    {
      printf("%s gl vendor: %s\n", prefix, text((const char*)get_string(GL_VENDOR)));
      printf("%s gl renderer: %s\n", prefix, text((const char*)get_string(GL_RENDERER)));
      printf("%s gl version: %s\n", prefix, text((const char*)get_string(GL_VERSION)));
      made = 1;
    }
    else
    {
      printf("%s opengl: glGetString is not reachable through eglGetProcAddress\n", prefix);
    }
  }
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface != EGL_NO_SURFACE)
  {
    eglDestroySurface(display, surface);
  }
  eglDestroyContext(display, context);
  return made;
}

int main(void)
{
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
    (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  int any = 0;
  int gpu = -1;
  int software = 0;

  printf("egl client extensions: %s\n", text(client));
  if (!client || !get_platform_display)
  {
    printf("egl: no client extensions or no eglGetPlatformDisplayEXT (no EGL vendor library "
           "loaded: is there a glvnd vendor file for the driver?)\n");
    printf("chosen: none\n");
    return 1;
  }
  if (has_extension(client, "EGL_EXT_device_enumeration") &&
    has_extension(client, "EGL_EXT_platform_device"))
  {
    PFNEGLQUERYDEVICESEXTPROC query_devices =
      (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string =
      (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    EGLDeviceEXT devices[32];
    EGLint count = 0;
    EGLint n;
    if (query_devices && query_device_string && query_devices(32, devices, &count))
    {
      printf("egl devices: %d\n", (int)count);
      for (n = 0; n < count; ++n)
      {
        char prefix[32];
        const char* extensions = query_device_string(devices[n], EGL_EXTENSIONS);
        const int is_software = has_extension(extensions, "EGL_MESA_device_software");
        snprintf(prefix, sizeof prefix, "device %d", (int)n);
        printf("%s: %s\n", prefix, is_software ? "Mesa's software device" : "hardware");
        printf("%s extensions: %s\n", prefix, text(extensions));
        if (has_extension(extensions, "EGL_EXT_device_drm"))
        {
          printf("%s drm file: %s\n", prefix,
            text(query_device_string(devices[n], EGL_DRM_DEVICE_FILE_EXT)));
        }
        if (has_extension(extensions, "EGL_EXT_device_drm_render_node"))
        {
          printf("%s render node: %s\n", prefix,
            text(query_device_string(devices[n], EGL_DRM_RENDER_NODE_FILE_EXT)));
        }
        if (report_display(prefix, get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[n], NULL)))
        {
          any = 1;
          if (!is_software && gpu < 0)
          {
            gpu = (int)n;
          }
        }
      }
    }
    else
    {
      printf("egl devices: none listed\n");
    }
  }
  else
  {
    printf("egl devices: no device platform (EGL_EXT_device_enumeration, EGL_EXT_platform_device)\n");
  }
  if (has_extension(client, "EGL_MESA_platform_surfaceless"))
  {
    if (report_display("surfaceless",
          get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL)))
    {
      any = 1;
      software = 1;
    }
  }
  else
  {
    printf("surfaceless: no Mesa surfaceless platform (no Mesa EGL vendor loaded)\n");
  }
  if (gpu >= 0)
  {
    printf("chosen: gpu %d\n", gpu);
  }
  else
  {
    printf("chosen: %s\n", software ? "software" : "none");
  }
  return any ? 0 : 1;
}
