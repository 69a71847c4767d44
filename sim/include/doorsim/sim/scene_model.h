#pragma once
// A scene compiled into MuJoCo: the mjModel (shared read-only by every renderer) plus, per MuJoCo
// geom id, its semantic class, material and fixture from the scene truth.
#include <memory>
#include <string>
#include <vector>

#include "doorsim/robot_model/camera_intrinsics.h"
#include "doorsim/scenes/scene_builder.h"

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace doorsim::sim {

class SceneModel {
 public:
  /// Compiles the scene's MJCF (in memory, through MuJoCo's VFS). The offscreen buffer is sized
  /// for `intrinsics`. A compile failure is an InputError naming the scene.
  static std::shared_ptr<const SceneModel> compile(const scenes::SceneBuild& build,
                                                   const robot_model::CameraIntrinsics& intrinsics);
  ~SceneModel();
  SceneModel(const SceneModel&) = delete;
  SceneModel& operator=(const SceneModel&) = delete;

  const mjModel* model() const { return model_; }
  const scenes::SceneBuild& build() const { return build_; }
  const scenes::SceneTruth& truth() const { return build_.truth; }
  const std::string& mjcf() const { return mjcf_; }
  const robot_model::CameraIntrinsics& intrinsics() const { return intrinsics_; }

  int geom_count() const { return static_cast<int>(truth_index_.size()); }
  /// Index into truth().geoms of a MuJoCo geom id, or -1.
  int truth_index(int geom_id) const {
    return (geom_id < 0 || geom_id >= static_cast<int>(truth_index_.size())) ? -1 : truth_index_[geom_id];
  }
  scenes::SemanticClass geom_class(int geom_id) const;
  scenes::Material geom_material(int geom_id) const;

 private:
  SceneModel() = default;
  mjModel* model_ = nullptr;
  scenes::SceneBuild build_;
  std::string mjcf_;
  robot_model::CameraIntrinsics intrinsics_;
  std::vector<int> truth_index_;
};

}  // namespace doorsim::sim
