#include "obspace/render/render.h"

#include <dlfcn.h>
#include <algorithm>
#include <fmt/core.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "obspace/util/files.h"

namespace obspace {
namespace {

// OSMesa's entry points, loaded at run time so that programs that never
// render need neither the library nor a GL driver.
using OSMesaContext = void*;
using CreateContextExt = OSMesaContext (*)(unsigned format, int depth, int stencil, int accum, OSMesaContext share);
using MakeCurrent = unsigned char (*)(OSMesaContext ctx, void* buffer, unsigned type, int width, int height);
using DestroyContext = void (*)(OSMesaContext ctx);
constexpr unsigned kGlRgba = 0x1908, kGlUnsignedByte = 0x1401;

struct OsMesa {
  CreateContextExt create = nullptr;
  MakeCurrent make_current = nullptr;
  DestroyContext destroy = nullptr;
};

const OsMesa& LoadOsMesa() {
  static OsMesa api;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
    // RTLD_GLOBAL: MuJoCo's GL loader finds OSMesaGetProcAddress among the loaded symbols.
    void* lib = nullptr;
    const char* gl = std::getenv("MUJOCO_GL");
    if (gl && gl[0] && std::string(gl) != "osmesa") {
      // Set for other programs (mujoco's Python bindings): not an error here.
      fmt::print(stderr, "obspace: MUJOCO_GL={} ignored: obspace renders headless through OSMesa\n", gl);
    }
    const char* own = std::getenv("OBSPACE_OSMESA_LIBRARY");  // an OSMesa outside the loader's path
    std::vector<std::string> names;
    if (own && own[0]) names = {own};
    else names = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
    for (const std::string& name : names) {
      if ((lib = dlopen(name.c_str(), RTLD_NOW | RTLD_GLOBAL))) break;
    }
    if (!lib) {
      error = own && own[0] ? fmt::format("no headless OpenGL: OBSPACE_OSMESA_LIBRARY={} cannot be loaded", own)
                            : "no headless OpenGL: OSMesa's library (libOSMesa.so.8) is not installed; install "
                              "Debian's libosmesa6 (scripts/setup.sh does)";
      return;
    }
    api.create = reinterpret_cast<CreateContextExt>(dlsym(lib, "OSMesaCreateContextExt"));
    api.make_current = reinterpret_cast<MakeCurrent>(dlsym(lib, "OSMesaMakeCurrent"));
    api.destroy = reinterpret_cast<DestroyContext>(dlsym(lib, "OSMesaDestroyContext"));
    if (!api.create || !api.make_current || !api.destroy) {
      error = "no headless OpenGL: libOSMesa lacks OSMesaCreateContextExt/OSMesaMakeCurrent";
      api = {};
    }
  });
  if (!api.create) throw std::runtime_error(error);
  return api;
}

}  // namespace

struct Renderer::Impl {
  OSMesaContext gl = nullptr;
  std::vector<uint8_t> buffer;  // OSMesa's RGBA color buffer
  mjModel* m = nullptr;         // a copy: the offscreen size is a model setting
  mjData* d = nullptr;          // the state drawn (a copy of the caller's)
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  bool scene = false, context = false;
};

Renderer::Renderer(const mjModel& m, RenderOptions opt) : impl_(std::make_unique<Impl>()), opt_(std::move(opt)) {
  if (opt_.width < 16 || opt_.width > 4096 || opt_.height < 16 || opt_.height > 4096) {
    throw std::invalid_argument(fmt::format("frame size {}x{}: width and height must be in 16..4096", opt_.width,
                                            opt_.height));
  }
  int camera = -1;
  if (!opt_.camera.empty()) {
    camera = mj_name2id(&m, mjOBJ_CAMERA, opt_.camera.c_str());
    if (camera < 0) {
      std::string names;
      for (int c = 0; c < m.ncam; ++c) {
        const char* n = mj_id2name(&m, mjOBJ_CAMERA, c);
        names += (names.empty() ? "" : ", ") + std::string(n && n[0] ? n : "(unnamed)");
      }
      throw std::invalid_argument(fmt::format("camera '{}' is not in the model; its cameras: {} (leave it out for "
                                              "the tracking camera)", opt_.camera, names.empty() ? "none" : names));
    }
  }
  const OsMesa& api = LoadOsMesa();
  Impl& r = *impl_;
  r.gl = api.create(kGlRgba, 24, 8, 0, nullptr);
  if (!r.gl) throw std::runtime_error("no headless OpenGL: OSMesa could not make a context (OSMesaCreateContextExt)");
  r.buffer.resize(static_cast<size_t>(opt_.width) * opt_.height * 4);
  if (!api.make_current(r.gl, r.buffer.data(), kGlUnsignedByte, opt_.width, opt_.height)) {
    api.destroy(r.gl);
    throw std::runtime_error("no headless OpenGL: OSMesa could not make its context current");
  }
  r.m = mj_copyModel(nullptr, &m);
  r.m->vis.global.offwidth = opt_.width;
  r.m->vis.global.offheight = opt_.height;
  r.d = mj_makeData(r.m);
  mjv_defaultScene(&r.scn);
  mjv_defaultCamera(&r.cam);
  mjv_defaultOption(&r.opt);
  mjr_defaultContext(&r.con);
  mjv_makeScene(r.m, &r.scn, 2000);
  r.scene = true;
  // Shadows and reflections cost a software renderer most of a frame.
  r.scn.flags[mjRND_SHADOW] = 0;
  r.scn.flags[mjRND_REFLECTION] = 0;
  // Captions legible at any size: the font scales with the frame.
  mjr_makeContext(r.m, &r.con, opt_.width <= 240 ? mjFONTSCALE_50 : (opt_.width <= 480 ? mjFONTSCALE_100 : mjFONTSCALE_150));
  r.context = true;
  if (!r.con.offFBO) throw std::runtime_error("no headless OpenGL: MuJoCo could not make its offscreen framebuffer");
  mjr_setBuffer(mjFB_OFFSCREEN, &r.con);
  if (camera >= 0) {
    r.cam.type = mjCAMERA_FIXED;
    r.cam.fixedcamid = camera;
  } else {
    // From the side (looking along +y at the x-z plane of the planar
    // robots), following the first body below the world.
    r.cam.type = mjCAMERA_TRACKING;
    r.cam.trackbodyid = m.nbody > 1 ? 1 : 0;
    // Far enough to frame the robot (its geoms at the model's reference
    // pose, the world's floor left out), whatever the scene's extent.
    mj_forward(r.m, r.d);
    double radius = 0.25;
    const mjtNum* centre = r.d->xpos + 3 * r.cam.trackbodyid;
    for (int g = 0; g < m.ngeom; ++g) {
      if (m.geom_bodyid[g] == 0) continue;
      const mjtNum* p = r.d->geom_xpos + 3 * g;
      const double dx = p[0] - centre[0], dy = p[1] - centre[1], dz = p[2] - centre[2];
      radius = std::max(radius, std::sqrt(dx * dx + dy * dy + dz * dz) + m.geom_rbound[g]);
    }
    r.cam.distance = 3.0 * radius;
    r.cam.azimuth = 90.0;
    r.cam.elevation = -10.0;
  }
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  if (r.context) mjr_freeContext(&r.con);
  if (r.scene) mjv_freeScene(&r.scn);
  if (r.d) mj_deleteData(r.d);
  if (r.m) mj_deleteModel(r.m);
  if (r.gl) LoadOsMesa().destroy(r.gl);
}

Frame Renderer::Render(const mjData& d, const std::string& caption) {
  Impl& r = *impl_;
  const OsMesa& api = LoadOsMesa();
  api.make_current(r.gl, r.buffer.data(), kGlUnsignedByte, opt_.width, opt_.height);
  mj_copyData(r.d, r.m, &d);
  mjv_updateScene(r.m, r.d, &r.opt, nullptr, &r.cam, mjCAT_ALL, &r.scn);
  const mjrRect viewport = {0, 0, opt_.width, opt_.height};
  mjr_render(viewport, &r.scn, &r.con);
  if (!caption.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, caption.c_str(), nullptr, &r.con);
  Frame f;
  f.width = opt_.width;
  f.height = opt_.height;
  std::vector<uint8_t> flipped(static_cast<size_t>(f.width) * f.height * 3);
  mjr_readPixels(flipped.data(), nullptr, viewport, &r.con);
  // OpenGL's rows run bottom to top.
  f.rgb.resize(flipped.size());
  const size_t row = static_cast<size_t>(f.width) * 3;
  for (int y = 0; y < f.height; ++y) {
    std::copy_n(flipped.data() + static_cast<size_t>(f.height - 1 - y) * row, row, f.rgb.data() + y * row);
  }
  return f;
}

std::string VideoFormats() { return ".mp4, .webm, .gif, or a folder of PNGs"; }

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  namespace fs = std::filesystem;
  const std::string ext = fs::path(path).extension().string();
  std::string codec;
  const bool frames = path.find("%05d.png") != std::string::npos;
  if (frames) codec = "-c:v png";
  else if (ext == ".mp4") codec = "-c:v libx264 -pix_fmt yuv420p -preset veryfast -crf 23 -movflags +faststart";
  else if (ext == ".webm") codec = "-c:v libvpx-vp9 -b:v 0 -crf 45 -deadline realtime -cpu-used 8";
  else if (ext == ".gif") codec = "-filter_complex '[0:v]split[a][b];[a]palettegen=max_colors=64[p];[b][p]paletteuse'";
  else throw std::invalid_argument(fmt::format("video '{}': the format is not known by its extension; valid: {}", path,
                                               VideoFormats()));
  if (!(fps > 0 && fps <= 1000)) throw std::invalid_argument(fmt::format("fps {} must be in (0, 1000]", fps));
  // mp4 and H.264 need even sizes.
  if ((width % 2 || height % 2) && ext == ".mp4") {
    throw std::invalid_argument(fmt::format("an mp4 needs an even width and height, not {}x{}", width, height));
  }
  const fs::path parent = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  tmp_ = frames ? path : (parent / fmt::format(".{}.tmp-{}{}", fs::path(path).stem().string(), getpid(), ext)).string();
  log_ = (parent / fmt::format(".{}.ffmpeg-{}.log", fs::path(path).filename().string(), getpid())).string();
  if (frames) {
    const std::string dir = fs::path(path).parent_path().string();
    log_ = (fs::path(dir) / ".ffmpeg.log").string();
  }
  const std::string cmd =
      fmt::format("ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s {}x{} -r {} -i - {} '{}' 2>'{}'",
                  width, height, fps, codec, tmp_, log_);
  signal(SIGPIPE, SIG_IGN);  // a failed ffmpeg is reported by Close, not by a signal that kills us
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg (install Debian's ffmpeg; scripts/setup.sh does)");
}

VideoWriter::~VideoWriter() {
  if (pipe_) {
    pclose(pipe_);
    std::error_code ec;
    if (tmp_ != path_) std::filesystem::remove(tmp_, ec);
    std::filesystem::remove(log_, ec);
  }
}

void VideoWriter::Add(const Frame& f) {
  if (f.width != width_ || f.height != height_) {
    throw std::invalid_argument(fmt::format("frame {}x{} in a {}x{} video", f.width, f.height, width_, height_));
  }
  if (std::fwrite(f.rgb.data(), 1, f.rgb.size(), pipe_) != f.rgb.size()) {
    throw std::runtime_error(fmt::format("ffmpeg stopped taking frames for '{}'", path_));
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  std::string err;
  try {
    err = ReadTextFile(log_);
  } catch (const std::exception&) {
  }
  std::error_code ec;
  std::filesystem::remove(log_, ec);
  if (status != 0) {
    if (tmp_ != path_) std::filesystem::remove(tmp_, ec);
    while (!err.empty() && err.back() == '\n') err.pop_back();
    const size_t nl = err.rfind('\n');
    if (status == 127 << 8 || err.find("not found") != std::string::npos) {
      throw std::runtime_error("ffmpeg is not installed (Debian's ffmpeg writes the videos; scripts/setup.sh installs it)");
    }
    throw std::runtime_error(fmt::format("ffmpeg failed writing '{}': {}", path_,
                                         nl == std::string::npos ? err : err.substr(nl + 1)));
  }
  if (tmp_ != path_) {
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot move the video to '{}': {}", path_, ec.message()));
  }
}

}  // namespace obspace
