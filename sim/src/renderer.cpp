#include "doorsim/sim/renderer.h"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace doorsim::sim {
namespace {
// mjr_makeContext loads OpenGL function pointers into process-wide tables; do that one thread at
// a time.
std::mutex& context_mutex() {
  static std::mutex m;
  return m;
}

// OSMesa contexts are kept for the next Renderer instead of destroyed: llvmpipe compiles its
// shader variants per context, so a fresh context pays that again at its first renders
// (docs/PERFORMANCE.md: a suite of generated scenes makes one Renderer per scenario). A context is
// current on one thread at a time; the pool only hands out idle ones.
class GlContextPool {
 public:
  OSMesaContext acquire() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        OSMesaContext c = idle_.back();
        idle_.pop_back();
        return c;
      }
    }
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (c == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
    return c;
  }
  void release(OSMesaContext c) {
    std::lock_guard<std::mutex> lock(mutex_);
    idle_.push_back(c);
  }

 private:
  std::mutex mutex_;
  std::vector<OSMesaContext> idle_;
};

GlContextPool& gl_pool() {
  static GlContextPool* pool = new GlContextPool;  // never destroyed: contexts live to process exit
  return *pool;
}
}  // namespace

struct Renderer::Impl {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;  // OSMesa's own (unused) window buffer
  mjData* data = nullptr;
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  mjvPerturb pert;
  int width = 0, height = 0;
  RenderClipping clip;
  double fy = 0.0;
  std::vector<unsigned char> rgb_rows;  // bottom-up, as read
  std::vector<float> depth_rows;
  int pending_depth_width = 0;  // start_depth's viewport width, until finish_depth reads it
  std::vector<int> segid_to_geom;
  std::vector<bool> glass;  // per geom id: Material::kGlass

  void make_current() {
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  // Scene geoms from the static data, and a camera that reproduces the pinhole intrinsics: the
  // vertical extent of the near plane is set from fy, MuJoCo matches the horizontal one to the
  // aspect ratio (square pixels), and the principal point is the image centre.
  void update_scene(const mjModel* m, const Eigen::Isometry3d& X_WC, const std::vector<bool>* hidden = nullptr) {
    mjv_updateScene(m, data, &opt, &pert, &cam, mjCAT_ALL, &scn);
    const int segids = scn.ngeom;
    if (hidden != nullptr) {
      // Leave the hidden geoms out of the visual scene (their segids stay unique and unused).
      int kept = 0;
      for (int i = 0; i < scn.ngeom; ++i) {
        const mjvGeom& g = scn.geoms[i];
        const bool hide = g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < static_cast<int>(hidden->size()) &&
                          (*hidden)[g.objid];
        if (!hide) scn.geoms[kept++] = g;
      }
      scn.ngeom = kept;
    }
    const Eigen::Vector3d p = X_WC.translation();
    const Eigen::Vector3d forward = X_WC.linear().col(2);
    const Eigen::Vector3d up = -X_WC.linear().col(1);
    const double half_h = clip.near_m * (0.5 * height) / fy;
    for (int i = 0; i < 2; ++i) {
      mjvGLCamera& c = scn.camera[i];
      for (int k = 0; k < 3; ++k) {
        c.pos[k] = static_cast<float>(p[k]);
        c.forward[k] = static_cast<float>(forward[k]);
        c.up[k] = static_cast<float>(up[k]);
      }
      c.frustum_center = 0.0f;
      c.frustum_bottom = static_cast<float>(-half_h);
      c.frustum_top = static_cast<float>(half_h);
      c.frustum_near = static_cast<float>(clip.near_m);
      c.frustum_far = static_cast<float>(clip.far_m);
    }
    scn.enabletransform = 0;
    segid_to_geom.assign(segids + 1, -1);
    for (int i = 0; i < scn.ngeom; ++i) {
      const mjvGeom& g = scn.geoms[i];
      if (g.objtype == mjOBJ_GEOM && g.segid >= 0 && g.segid < static_cast<int>(segid_to_geom.size())) {
        segid_to_geom[g.segid] = g.objid;
      }
    }
  }

  void set_segmentation(bool on) {
    scn.flags[mjRND_SEGMENT] = on;
    scn.flags[mjRND_IDCOLOR] = on;
    scn.flags[mjRND_SHADOW] = 0;
    scn.flags[mjRND_REFLECTION] = 0;
    scn.flags[mjRND_SKYBOX] = 0;
    scn.flags[mjRND_FOG] = 0;
    scn.flags[mjRND_HAZE] = 0;
  }

  // Depth buffer value (glFrustum projection, [0, 1]) to metric depth along the optical axis.
  float linear_depth(float d) const {
    if (d >= 1.0f) return std::numeric_limits<float>::quiet_NaN();
    const double n = clip.near_m, f = clip.far_m;
    const double z_ndc = 2.0 * d - 1.0;
    return static_cast<float>(2.0 * f * n / (f + n - z_ndc * (f - n)));
  }

  void read_depth(cv::Mat& depth_m, int w) {
    depth_m.create(height, w, CV_32FC1);
    for (int r = 0; r < height; ++r) {
      const float* src = depth_rows.data() + static_cast<std::size_t>(height - 1 - r) * w;
      float* dst = depth_m.ptr<float>(r);
      for (int c = 0; c < w; ++c) dst[c] = linear_depth(src[c]);
    }
  }
};

Renderer::Renderer(std::shared_ptr<const SceneModel> scene, RenderClipping clipping)
    : scene_(std::move(scene)), impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const mjModel* m = scene_->model();
  s.width = scene_->intrinsics().width;
  s.height = scene_->intrinsics().height;
  s.fy = scene_->intrinsics().fy;
  s.clip = clipping;
  s.gl = gl_pool().acquire();
  s.gl_buffer.assign(static_cast<std::size_t>(s.width) * s.height * 4, 0);
  s.make_current();
  s.data = mj_makeData(m);
  mj_forward(m, s.data);
  mjv_defaultScene(&s.scn);
  mjv_defaultOption(&s.opt);
  mjv_defaultCamera(&s.cam);
  mjv_defaultPerturb(&s.pert);
  mjr_defaultContext(&s.con);
  {
    std::lock_guard<std::mutex> lock(context_mutex());
    mjv_makeScene(m, &s.scn, m->ngeom + 100);
    mjr_makeContext(m, &s.con, mjFONTSCALE_100);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  if (s.con.currentBuffer != mjFB_OFFSCREEN || s.con.offWidth < s.width + 2 * kProjectorMarginPx ||
      s.con.offHeight < s.height) {
    throw std::runtime_error("MuJoCo offscreen buffer unavailable or smaller than the image");
  }
  s.glass.assign(m->ngeom, false);
  for (int id = 0; id < m->ngeom; ++id) s.glass[id] = scene_->geom_material(id) == scenes::Material::kGlass;
  s.rgb_rows.resize(static_cast<std::size_t>(s.width) * s.height * 3);
  s.depth_rows.resize(static_cast<std::size_t>(s.width) * s.height);
}

Renderer::~Renderer() {
  Impl& s = *impl_;
  if (s.gl != nullptr) {
    OSMesaMakeCurrent(s.gl, s.gl_buffer.data(), GL_UNSIGNED_BYTE, s.width, s.height);
    mjr_freeContext(&s.con);
    mjv_freeScene(&s.scn);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    gl_pool().release(s.gl);
  }
  if (s.data != nullptr) mj_deleteData(s.data);
}

RenderImages Renderer::render(const Eigen::Isometry3d& X_WC, bool with_rgb, bool see_through_glass) {
  Impl& s = *impl_;
  const mjModel* m = scene_->model();
  s.make_current();
  const mjrRect viewport{0, 0, s.width, s.height};
  RenderImages out;

  s.update_scene(m, X_WC, see_through_glass ? &s.glass : nullptr);
  s.set_segmentation(true);
  mjr_render(viewport, &s.scn, &s.con);
  s.depth_rows.resize(static_cast<std::size_t>(s.width) * s.height);
  mjr_readPixels(s.rgb_rows.data(), s.depth_rows.data(), viewport, &s.con);
  s.read_depth(out.depth_m, s.width);
  out.geom_id.create(s.height, s.width, CV_32SC1);
  const int nseg = static_cast<int>(s.segid_to_geom.size());
  for (int r = 0; r < s.height; ++r) {
    const unsigned char* src = s.rgb_rows.data() + static_cast<std::size_t>(s.height - 1 - r) * s.width * 3;
    int* dst = out.geom_id.ptr<int>(r);
    for (int c = 0; c < s.width; ++c) {
      const int code = src[3 * c] | (src[3 * c + 1] << 8) | (src[3 * c + 2] << 16);  // segid + 1
      dst[c] = (code > 0 && code <= nseg) ? s.segid_to_geom[code - 1] : -1;
    }
  }

  if (with_rgb) {
    s.set_segmentation(false);
    mjr_render(viewport, &s.scn, &s.con);
    mjr_readPixels(s.rgb_rows.data(), nullptr, viewport, &s.con);
    out.bgr.create(s.height, s.width, CV_8UC3);
    for (int r = 0; r < s.height; ++r) {
      const unsigned char* src = s.rgb_rows.data() + static_cast<std::size_t>(s.height - 1 - r) * s.width * 3;
      unsigned char* dst = out.bgr.ptr<unsigned char>(r);
      for (int c = 0; c < s.width; ++c) {
        dst[3 * c] = src[3 * c + 2];
        dst[3 * c + 1] = src[3 * c + 1];
        dst[3 * c + 2] = src[3 * c];
      }
    }
  }
  return out;
}

void Renderer::render_depth(const Eigen::Isometry3d& X_WC, int margin_px, cv::Mat& depth_m, bool see_through_glass) {
  start_depth(X_WC, margin_px, see_through_glass);
  finish_depth(depth_m);
}

void Renderer::start_depth(const Eigen::Isometry3d& X_WC, int margin_px, bool see_through_glass) {
  Impl& s = *impl_;
  if (margin_px < 0 || margin_px > kProjectorMarginPx) throw std::invalid_argument("render_depth: bad margin");
  s.make_current();
  s.pending_depth_width = s.width + 2 * margin_px;
  // MuJoCo widens the frustum to the viewport's aspect ratio, so the focal length stays fy.
  const mjrRect viewport{0, 0, s.pending_depth_width, s.height};
  s.update_scene(scene_->model(), X_WC, see_through_glass ? &s.glass : nullptr);
  s.set_segmentation(true);  // unlit: the cheapest pass
  mjr_render(viewport, &s.scn, &s.con);
  glFlush();  // llvmpipe's threads start rasterizing now, not at the read-back
}

void Renderer::finish_depth(cv::Mat& depth_m) {
  Impl& s = *impl_;
  const int w = s.pending_depth_width;
  if (w <= 0) throw std::logic_error("finish_depth without start_depth");
  s.make_current();
  const mjrRect viewport{0, 0, w, s.height};
  s.depth_rows.resize(static_cast<std::size_t>(w) * s.height);
  mjr_readPixels(nullptr, s.depth_rows.data(), viewport, &s.con);
  s.read_depth(depth_m, w);
  s.pending_depth_width = 0;
}

}  // namespace doorsim::sim
