#pragma once
// Shared by `render` and `demo`: compile a scene, render one view, describe the result.
#include <filesystem>
#include <ostream>

#include "doorsim/scenes/scene_spec.h"
#include "doorsim/sim/frame_source.h"

namespace doorsim::tools {

/// Compiles the scene (640×480 Xtion intrinsics) and renders the view through the sensor model.
sim::Frame render_view(const scenes::SceneSpec& spec, const sim::ViewRequest& view,
                       const sim::SensorProfile& sensor);

/// One line per handle: kind, type, side, and where its grasp point is in C and in the image.
void print_frame_summary(std::ostream& out, const sim::Frame& frame);

/// A side-by-side picture of the frame at half size: colour | depth (0.5–3.5 m colour-mapped,
/// black = no return) | labels (a colour per class).
cv::Mat frame_overview(const sim::Frame& frame);

}  // namespace doorsim::tools
