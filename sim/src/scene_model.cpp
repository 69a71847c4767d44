#include "doorsim/sim/scene_model.h"

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>

#include "doorsim/core/input_error.h"
#include "doorsim/sim/renderer.h"

namespace doorsim::sim {

std::shared_ptr<const SceneModel> SceneModel::compile(const scenes::SceneBuild& build,
                                                      const robot_model::CameraIntrinsics& intrinsics) {
  std::shared_ptr<SceneModel> scene(new SceneModel());
  scene->build_ = build;
  scene->intrinsics_ = intrinsics;
  // The offscreen buffer is wider than the image: the projector's depth view needs a margin.
  scene->mjcf_ = scenes::to_mjcf(build, {intrinsics.width + 2 * Renderer::kProjectorMarginPx, intrinsics.height});

  // mjVFS is about 2 MB: keep it off the (worker thread) stack.
  auto vfs_holder = std::make_unique<mjVFS>();
  mjVFS& vfs = *vfs_holder;
  mj_defaultVFS(&vfs);
  const char* kFile = "scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, kFile, static_cast<int>(scene->mjcf_.size())) != 0) {
    throw InputError(build.spec.source_file, "", "", "cannot stage the scene's MJCF in MuJoCo's VFS");
  }
  const int index = mj_findFileVFS(&vfs, kFile);
  std::memcpy(vfs.filedata[index], scene->mjcf_.data(), scene->mjcf_.size());
  char error[1000] = "";
  scene->model_ = mj_loadXML(kFile, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (scene->model_ == nullptr) {
    throw InputError(build.spec.source_file, "", "", std::string("MuJoCo rejected the scene: ") + error);
  }
  // Shadows are never rendered (Renderer turns mjRND_SHADOW off), but mjr_makeContext allocates
  // and clears a shadowsize² depth texture regardless: 4096² (the default) was 64 MB memset per
  // Renderer, most of a new scene's 270 ms (docs/PERFORMANCE.md). Size 0 makes no shadow map.
  scene->model_->vis.quality.shadowsize = 0;
  scene->truth_index_.assign(scene->model_->ngeom, -1);
  for (std::size_t i = 0; i < build.truth.geoms.size(); ++i) {
    const int id = mj_name2id(scene->model_, mjOBJ_GEOM, build.truth.geoms[i].name.c_str());
    if (id >= 0) scene->truth_index_[id] = static_cast<int>(i);
  }
  return scene;
}

SceneModel::~SceneModel() {
  if (model_ != nullptr) mj_deleteModel(model_);
}

scenes::SemanticClass SceneModel::geom_class(int geom_id) const {
  const int i = truth_index(geom_id);
  return i < 0 ? scenes::SemanticClass::kNone : build_.truth.geoms[i].cls;
}

scenes::Material SceneModel::geom_material(int geom_id) const {
  const int i = truth_index(geom_id);
  return i < 0 ? scenes::Material::kMatte : build_.truth.geoms[i].material;
}

}  // namespace doorsim::sim
