#include "offscreen_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>

namespace flyaware::sim {
namespace {

// OSMesa entry points, looked up at run time so that only EGL is linked.
using OSMesaContextPtr = void*;
using CreateContextExtFn = OSMesaContextPtr (*)(unsigned format, int depth, int stencil, int accum,
                                                OSMesaContextPtr share);
using MakeCurrentFn = unsigned char (*)(OSMesaContextPtr, void* buffer, unsigned type, int w,
                                        int h);
using DestroyContextFn = void (*)(OSMesaContextPtr);
constexpr unsigned kOsMesaRgba = 0x1908;      // OSMESA_RGBA == GL_RGBA
constexpr unsigned kGlUnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE

}  // namespace

bool OffscreenRenderer::initEgl(std::string* why) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) {
    *why = "eglGetPlatformDisplayEXT unavailable";
    return false;
  }
  EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
    *why = "no surfaceless EGL display";
    return false;
  }
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_STENCIL_SIZE,
                                   8,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) {
    eglTerminate(dpy);
    *why = "no EGL config with a 24-bit depth buffer";
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(dpy);
    *why = "eglBindAPI(EGL_OPENGL_API) failed";
    return false;
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    if (ctx != EGL_NO_CONTEXT)
      eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    *why = "cannot make a compatibility-profile EGL context current";
    return false;
  }
  egl_display_ = dpy;
  egl_context_ = ctx;
  backend_ = "egl";
  return true;
}

bool OffscreenRenderer::initOsMesa(std::string* why) {
  osmesa_lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
  if (!osmesa_lib_) {
    *why = "libOSMesa.so.8 not found";
    return false;
  }
  auto create = reinterpret_cast<CreateContextExtFn>(dlsym(osmesa_lib_, "OSMesaCreateContextExt"));
  auto make_current = reinterpret_cast<MakeCurrentFn>(dlsym(osmesa_lib_, "OSMesaMakeCurrent"));
  if (!create || !make_current) {
    *why = "libOSMesa lacks OSMesaCreateContextExt/OSMesaMakeCurrent";
    return false;
  }
  osmesa_context_ = create(kOsMesaRgba, 24, 8, 0, nullptr);
  osmesa_buffer_.reset(new unsigned char[4 * static_cast<size_t>(width_) * height_]);
  if (!osmesa_context_ ||
      !make_current(osmesa_context_, osmesa_buffer_.get(), kGlUnsignedByte, width_, height_)) {
    *why = "cannot make an OSMesa context current";
    return false;
  }
  backend_ = "osmesa";
  return true;
}

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(const mjModel* m, int width,
                                                                     int height) {
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    return makeError(
        ErrorCode::kInvalidArgument,
        "camera " + std::to_string(width) + "x" + std::to_string(height) +
            " exceeds the model's offscreen buffer (visual/global offwidth, offheight)");
  }
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->width_ = width;
  r->height_ = height;
  std::string why_egl, why_osmesa;
  const char* pref = std::getenv("FLYAWARE_GL");
  const bool want_osmesa = pref && std::strcmp(pref, "osmesa") == 0;
  if (want_osmesa || !r->initEgl(&why_egl)) {
    if (!r->initOsMesa(&why_osmesa)) {
      return makeError(ErrorCode::kInvalidArgument,
                       "no headless GL: EGL: " + why_egl + "; OSMesa: " + why_osmesa);
    }
  }
  mjv_defaultScene(&r->scene_);
  mjv_makeScene(m, &r->scene_, 2000);
  r->scene_made_ = true;
  mjv_defaultOption(&r->option_);
  for (int i = 0; i < mjNGROUP; ++i)
    r->option_.sitegroup[i] = 0;
  mjv_defaultCamera(&r->camera_);
  r->camera_.type = mjCAMERA_FIXED;
  mjr_defaultContext(&r->context_);
  mjr_makeContext(m, &r->context_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &r->context_);
  if (r->context_.currentBuffer != mjFB_OFFSCREEN) {
    return makeError(ErrorCode::kInvalidArgument, "offscreen framebuffer unavailable");
  }
  r->scene_.flags[mjRND_SHADOW] = 0;
  r->scene_.flags[mjRND_REFLECTION] = 0;
  r->scene_.flags[mjRND_SKYBOX] = 0;
  return r;
}

void OffscreenRenderer::capture(const mjModel* m, mjData* d, int camera_id) {
  camera_.fixedcamid = camera_id;
  mjv_updateScene(m, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
}

void OffscreenRenderer::renderCaptured(unsigned char* rgb, float* depth) {
  const mjrRect viewport{0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb, depth, viewport, &context_);
}

bool OffscreenRenderer::release() {
  if (egl_display_) {
    return eglMakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT) == EGL_TRUE;
  }
  return false;  // an OSMesa context stays with its thread
}

bool OffscreenRenderer::acquire() {
  if (egl_display_) {
    return eglMakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context_) == EGL_TRUE;
  }
  return false;
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  if (scene_made_)
    mjv_freeScene(&scene_);
  if (egl_display_) {
    eglMakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (egl_context_)
      eglDestroyContext(egl_display_, egl_context_);
    eglTerminate(egl_display_);
  }
  if (osmesa_context_ && osmesa_lib_) {
    auto destroy = reinterpret_cast<DestroyContextFn>(dlsym(osmesa_lib_, "OSMesaDestroyContext"));
    if (destroy)
      destroy(osmesa_context_);
  }
}

}  // namespace flyaware::sim
