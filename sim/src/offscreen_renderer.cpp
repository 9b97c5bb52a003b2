#include "offscreen_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>

namespace flyaware::sim {
namespace {

// GL libraries are opened at run time, and only the one in use is made global: MuJoCo's GL
// loader takes the first of glX/egl/OSMesaGetProcAddress it finds in the process, so exactly
// one GL library may be visible to it (linking EGL would hide an OSMesa fallback).
template <typename Fn>
Fn symbol(void* lib, const char* name) {
  return reinterpret_cast<Fn>(dlsym(lib, name));
}

// OSMesa entry points.
using OSMesaContextPtr = void*;
using CreateContextExtFn = OSMesaContextPtr (*)(unsigned format, int depth, int stencil, int accum,
                                                OSMesaContextPtr share);
using MakeCurrentFn = unsigned char (*)(OSMesaContextPtr, void* buffer, unsigned type, int w,
                                        int h);
using DestroyContextFn = void (*)(OSMesaContextPtr);
constexpr unsigned kOsMesaRgba = 0x1908;      // OSMESA_RGBA == GL_RGBA
constexpr unsigned kGlUnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE

}  // namespace

struct OffscreenRenderer::Egl {
  decltype(&eglGetProcAddress) getProcAddress = nullptr;
  decltype(&eglInitialize) initialize = nullptr;
  decltype(&eglChooseConfig) chooseConfig = nullptr;
  decltype(&eglBindAPI) bindApi = nullptr;
  decltype(&eglCreateContext) createContext = nullptr;
  decltype(&eglMakeCurrent) makeCurrent = nullptr;
  decltype(&eglDestroyContext) destroyContext = nullptr;
  decltype(&eglTerminate) terminate = nullptr;
};

bool OffscreenRenderer::initEgl(std::string* why) {
  egl_lib_ = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (!egl_lib_) {
    *why = "libEGL.so.1 not found";
    return false;
  }
  egl_ = std::make_unique<Egl>();
  Egl& e = *egl_;
  e.getProcAddress = symbol<decltype(e.getProcAddress)>(egl_lib_, "eglGetProcAddress");
  e.initialize = symbol<decltype(e.initialize)>(egl_lib_, "eglInitialize");
  e.chooseConfig = symbol<decltype(e.chooseConfig)>(egl_lib_, "eglChooseConfig");
  e.bindApi = symbol<decltype(e.bindApi)>(egl_lib_, "eglBindAPI");
  e.createContext = symbol<decltype(e.createContext)>(egl_lib_, "eglCreateContext");
  e.makeCurrent = symbol<decltype(e.makeCurrent)>(egl_lib_, "eglMakeCurrent");
  e.destroyContext = symbol<decltype(e.destroyContext)>(egl_lib_, "eglDestroyContext");
  e.terminate = symbol<decltype(e.terminate)>(egl_lib_, "eglTerminate");
  const auto fail = [&](const std::string& what) {
    *why = what;
    egl_.reset();
    dlclose(egl_lib_);
    egl_lib_ = nullptr;
    return false;
  };
  if (!e.getProcAddress || !e.initialize || !e.chooseConfig || !e.bindApi || !e.createContext ||
      !e.makeCurrent || !e.destroyContext || !e.terminate) {
    return fail("libEGL lacks EGL 1.4 entry points");
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      e.getProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display)
    return fail("eglGetPlatformDisplayEXT unavailable");
  EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !e.initialize(dpy, &major, &minor)) {
    return fail("no surfaceless EGL display");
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
  if (!e.chooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) {
    e.terminate(dpy);
    return fail("no EGL config with a 24-bit depth buffer");
  }
  if (!e.bindApi(EGL_OPENGL_API)) {
    e.terminate(dpy);
    return fail("eglBindAPI(EGL_OPENGL_API) failed");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = e.createContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT || !e.makeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    if (ctx != EGL_NO_CONTEXT)
      e.destroyContext(dpy, ctx);
    e.terminate(dpy);
    return fail("cannot make a compatibility-profile EGL context current");
  }
  // Now let MuJoCo's loader see EGL (promote the library to global scope).
  dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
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
    return egl_->makeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT) ==
           EGL_TRUE;
  }
  return false;  // an OSMesa context stays with its thread
}

bool OffscreenRenderer::acquire() {
  if (egl_display_) {
    return egl_->makeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context_) ==
           EGL_TRUE;
  }
  return false;
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  if (scene_made_)
    mjv_freeScene(&scene_);
  if (egl_display_) {
    egl_->makeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (egl_context_)
      egl_->destroyContext(egl_display_, egl_context_);
    egl_->terminate(egl_display_);
  }
  if (osmesa_context_ && osmesa_lib_) {
    auto destroy = reinterpret_cast<DestroyContextFn>(dlsym(osmesa_lib_, "OSMesaDestroyContext"));
    if (destroy)
      destroy(osmesa_context_);
  }
}

}  // namespace flyaware::sim
