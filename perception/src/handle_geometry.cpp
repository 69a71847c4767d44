#include "doorsim/perception/handle_geometry.h"

#include <fmt/format.h>

#include <algorithm>

namespace doorsim::perception {

std::string implausible_handle_geometry(const Candidate& c, int type, const DetectorParams& p) {
  if (!p.geometry_gate || (type != 1 && type != 2)) return {};
  const double narrow = std::min(c.extent_m.x(), c.extent_m.y()), wide = std::max(c.extent_m.x(), c.extent_m.y());
  const char* what = type == 1 ? "knob" : "lever/bar";
  const auto cm = [](double m) { return m * 100.0; };
  if (p.border_gate && c.cut_by_image_border) {
    return fmt::format("{}: cut by the image border (its size is unknown)", what);
  }
  if (c.kind == CandidateKind::kSolid && c.extent_m.z() < p.handle_min_depth_m) {
    return fmt::format("{}: {:.1f} cm off the door < {:.1f} cm", what, cm(c.extent_m.z()), cm(p.handle_min_depth_m));
  }
  if (type == 1 && narrow < p.knob_min_width_m) {
    return fmt::format("knob: {:.1f} cm across < {:.1f} cm", cm(narrow), cm(p.knob_min_width_m));
  }
  if (type == 1 && c.kind == CandidateKind::kSolid && p.knob_top_min_width_m > 0 && c.top_extent_m.minCoeff() > 0 &&
      c.top_extent_m.minCoeff() < p.knob_top_min_width_m) {
    return fmt::format("knob: its outermost {:.1f} cm {:.1f} cm across < {:.1f} cm (a thumbturn's blade, not a knob)",
                       cm(p.top_layer_m), cm(c.top_extent_m.minCoeff()), cm(p.knob_top_min_width_m));
  }
  if (type == 1 && c.extent_m.x() > p.knob_max_width_m) {
    return fmt::format("knob: {:.1f} cm wide > {:.1f} cm", cm(c.extent_m.x()), cm(p.knob_max_width_m));
  }
  if (type == 1 && c.extent_m.y() > p.knob_max_height_m) {
    return fmt::format("knob: {:.1f} cm tall > {:.1f} cm", cm(c.extent_m.y()), cm(p.knob_max_height_m));
  }
  if (type == 1 && c.kind == CandidateKind::kSpecular && wide < p.specular_knob_min_length_m) {
    return fmt::format("knob: a hole {:.1f} cm long < {:.1f} cm (a flat reflective fitting, not a knob)", cm(wide),
                       cm(p.specular_knob_min_length_m));
  }
  if (type == 1 && c.kind == CandidateKind::kSpecular && p.knob_hole_min_glint_px > 0 && c.glint_px >= 0 &&
      c.glint_px < p.knob_hole_min_glint_px) {
    return fmt::format("knob: a hole with {} return(s) {:.0f}–{:.0f} cm in front of the door < {} (no glint: a flat "
                       "reflective fitting, not a knob)",
                       c.glint_px, cm(p.hole_glint_min_height_m), cm(p.hole_glint_max_height_m), p.knob_hole_min_glint_px);
  }
  if (type == 2 && c.extent_m.x() < p.lever_min_width_m && c.extent_m.y() < p.bar_min_height_m) {
    return fmt::format("lever/bar: {:.1f} cm wide < {:.1f} cm and {:.1f} cm tall < {:.1f} cm", cm(c.extent_m.x()),
                       cm(p.lever_min_width_m), cm(c.extent_m.y()), cm(p.bar_min_height_m));
  }
  return {};
}

}  // namespace doorsim::perception
