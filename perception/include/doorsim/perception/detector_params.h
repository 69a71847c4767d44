#pragma once
// Every parameter of the handle detector, in one struct, with the defaults the accuracy tests
// were run with. Lengths in m, angles in rad. Loadable from YAML (keys as the field names, angles
// with a _deg suffix); unknown keys and out-of-range values are InputErrors.
#include <filesystem>

namespace doorsim::perception {

struct DetectorParams {
  // Height band (thesis 5.2.2): keep points this high above the floor, m. Changeable at run time.
  // The thesis's 0.70–1.10 m cut every handle centred near the top of the handle heights (0.85–
  // 1.10 m, DESIGN.md) in half: a knob reaches 4 cm above its centre, and the camera pose is off
  // by up to 2 cm. With 1.10 m, a fifth of dev2's handles centred at 1.05–1.10 m were refused as
  // too small ("knob: 2.7 cm across < 3.0 cm"); hence 1.20 m (session 18, docs/ENSEMBLE.md).
  double min_height_m = 0.70;
  double max_height_m = 1.20;
  // Down-sampling (thesis 5.2.2): voxel grid leaf.
  double voxel_m = 0.01;

  // Door plane (thesis 5.2.3): RANSAC for the dominant plane whose normal is horizontal.
  double plane_distance_m = 0.008;       ///< inlier distance
  double plane_max_tilt_rad = 0.1745;    ///< normal within 10° of horizontal
  int plane_min_inliers = 150;           ///< voxels; fewer: no door plane
  int plane_max_iterations = 500;
  int max_planes = 3;  ///< the door and the walls beside it

  // Non-specular handles (thesis 5.2.4): points in a prism over the plane hull, clustered.
  double prism_min_height_m = 0.018;  ///< above the plane (clears noise, roses and flat plates)
  double prism_max_height_m = 0.15;
  double cluster_tolerance_m = 0.02;
  int cluster_min_points = 6;
  int cluster_max_points = 3000;
  double cluster_min_extent_m = 0.02;  ///< largest side of the cluster's box, m
  double cluster_max_extent_m = 0.50;
  double cluster_max_vertical_m = 0.30;  ///< taller clusters are door casings and jambs
  double grip_band_m = 0.02;  ///< grasp point from the points within this of the cluster's top
  double grip_radius_m = 0.01;  ///< … set this far back from their mean height (bar radius)
  /// The cluster's outermost height for the grip band: this quantile of its points' heights (1:
  /// the highest point, the default before session 19); points more than half a band above it are
  /// left out. 0.9 since session 19 (a lever's few mixed-depth outline points put its grasp point
  /// 5 cm off: dev2's `gen_0300461`, 5 false-positive views).
  double grip_top_quantile = 0.9;
  /// Two solid clusters whose footprints on the door (boxes in the plane) share at least this
  /// fraction of the smaller are one object (a knob's ball and the neck it hides, or one knob over
  /// two planes): only the one standing farther off its plane is kept. 0: off (before session 18).
  double solid_overlap_fraction = 0.3;
  /// The same test for two clusters over different planes, on the plane of the one that may be
  /// behind, with both clusters' heights off that plane (a knob's ball over a jamb beside an ajar
  /// door, its rose over the door; session 31): the other within prism_max_height_m of it, its
  /// footprint that fraction over the first's. Off: only on the plane of the one standing
  /// farther off its own plane, heights each off its own (sessions 18–30). On since session 31
  /// (dev, dev2, dev3 over two seeds: 2 false-positive views fewer a seed, no handle lost).
  bool solid_overlap_across_planes = true;

  // Specular handles (thesis 5.2.5): holes in the door plane's image.
  bool detect_specular = true;
  int hole_min_pixels = 12;
  /// The pixels without returns are opened with a square this many pixels on a side before they
  /// are cut into regions (no_returns.h): a brushed-metal leaf drops 5–15% of its pixels at random,
  /// and in 8-connected regions that speckle joins a chrome handle's hole to its neighbours (dev2's
  /// `gen_0300220`: a chrome knob on a brushed door answered Type 0 in every view). A hole is
  /// thicker than 3 px; speckle is not. 0 or 1: off.
  int speckle_open_px = 0;
  double hole_min_extent_m = 0.02;
  double hole_max_extent_m = 0.45;
  double hole_ring_plane_fraction = 0.5;  ///< of the pixels around the hole that must be door plane
  /// A region without returns that is no hole (it touches the image border, its ring is not door,
  /// it is too large) may be a handle's hole joined to a wide one: the gap past an ajar door's
  /// edge, a glass panel. The part of it a square this wide fits into is taken away and the rest
  /// tried as holes (0: off, the default; 0.08 measured on dev in session 10, docs/ENSEMBLE.md).
  double hole_split_width_m = 0.0;
  double hole_split_min_width_m = 0.012;  ///< … in pieces at least this thick (no slivers)
  /// A region without returns that is no hole may be a handle's hole joined by a line thinner
  /// than this to the image border or a larger region (the shadow line along an ajar door's
  /// edge): the region opened with a disc this wide is tried piece by piece (0: off).
  double hole_split_thin_m = 0.0;
  double grasp_offset_m = 0.06;           ///< grasp plane in front of the door (thesis: 6 cm)
  /// A hole's grasp point moves along the door, away from the camera, by this times the grasp
  /// offset times the view's slant (tangent of the ray's angle to the door normal): the hole is
  /// the handle's silhouette joined with the reflective rose behind it, seen past the handle, so
  /// its centroid sits towards the camera. Geometry gives ½ (the rose's far edge rises by
  /// offset × slant), and the catalogue's chrome knobs measured it (docs/PERFORMANCE.md).
  double specular_parallax_shift = 0.5;
  double merge_distance_m = 0.06;         ///< a hole this close to a solid candidate is its shadow
  int merge_margin_px = 6;                ///< … as is a hole whose box touches a solid candidate's

  // Handle side (thesis 5.2.6): Canny + Hough on the image of plane residuals.
  double side_canny_low = 40.0;
  double side_canny_high = 100.0;
  int side_hough_threshold = 25;
  double side_min_line_m = 0.12;          ///< shortest door-edge segment, m
  double side_max_line_tilt_rad = 0.2618; ///< from vertical, 15°
  double side_max_edge_distance_m = 0.40; ///< farthest a handle sits from its door edge
  double side_min_step_m = 0.015;         ///< another surface stands this far off the door plane
  /// The door's context (beyond the thesis): a Type 1/2 answer is accepted only for a candidate
  /// the side estimator finds a door edge for within side_max_edge_distance_m — an edge line, or
  /// another surface (jamb, casing, wall) beside it. Handles sit by the latch edge (knobs and
  /// levers 5.5–7.5 cm from it, their grip at most about 20 cm; pull bars 10–30 cm: DESIGN.md and
  /// scenes/generators/default.yaml); a bar in the middle of a leaf (a towel bar) or on a bare wall
  /// has no edge that near. Others become "unsure" with the miss cause "door context".
  bool require_door_edge = true;
  /// … that edge at most this far from the grasp point along the plane, m (≤ side_max_edge_distance_m).
  double door_edge_max_distance_m = 0.40;
  /// … and for a Type 1 (knob) answer at most this far (0: door_edge_max_distance_m). A knob's
  /// grasp point is its spindle, at the backset from the latch edge (5.5–7.5 cm in the generator,
  /// 6–7 cm in DESIGN.md); a knob-sized fitting farther off (a door stop, a card reader, a coat
  /// hook) is not a knob. 0.12 since session 27: of the generated training designs' Type 1
  /// candidates with a door edge found, 95% measure 6–9 cm and 16 of 533 more than 12 cm (an edge
  /// found elsewhere), against 70 of 103 door stops, 62 of 108 key cylinders, 22 of 37 coat hooks.
  /// Over dev, dev2, dev3 and two ensemble seeds: 79 false-positive views of 16,800 against 84,
  /// 5,978 handles against 6,009 (docs/ENSEMBLE.md, "Session 27").
  double knob_max_edge_distance_m = 0.12;
  /// A door face has one handle: of several handle answers on one plane, only the one nearest
  /// its door edge is accepted, the others become "unsure" (a towel bar or a second fitting near a
  /// door's handle is farther from the edge than the handle: a bar's centre at least half its
  /// length, a knob's or lever's grasp point at most about 20 cm). Turn off for double doors,
  /// whose two handles can share a plane.
  bool one_handle_per_door = true;
  /// … and a Type 1/2 answer that only its margin held back ("unsure"; the run's checks are
  /// asked only of answers above the margin, so a fragment of no handle's size competes as well)
  /// competes too: a handle answer farther from the edge than it is turned "unsure" (miss cause
  /// "door context"). Towel bars are taken where the door's own handle, nearer the edge, was missed
  /// (session 21: 52 of dev3's 60 towel-bar views, seed 2014). Since session 21: over dev, dev2 and
  /// dev3 and two ensemble seeds, 118 false-positive views of 16,800 against 159, 5,526 handles
  /// against 5,542 (docs/ENSEMBLE.md).
  bool one_handle_counts_unsure = true;
  /// … and a candidate of a handle's size that the ensemble answered Type 0 claims its door too,
  /// against a handle answer wider than tall whose near end lies at least this much farther from
  /// the door's edge than the claimant's (a near end: the grasp point less half the width); that
  /// answer becomes "unsure" (miss cause "door context"). A towel bar is taken where the door's own
  /// lever, nearer the edge, was answered Type 0 (27 of dev, dev2 and dev3's 43 towel-bar views,
  /// seed 2014). Near end against near end, because a horizontal pull reaches towards the edge past
  /// the fittings there, and a lever reaches from its rose away from it; not against a vertical
  /// bar, which can stand 10–30 cm from the edge with a deadbolt's thumbturn at 6 cm; and only a
  /// claimant off the edge as a handle's grasp point is (classify_candidates.cpp). Session 24
  /// (from the claimant's grasp point): over dev, dev2 and dev3 and two ensemble seeds, 97
  /// false-positive views of 16,800 against 118, 5,498 handles against 5,526. Session 25 (from its
  /// near end): 68 and 5,472 (docs/ENSEMBLE.md). 0: off.
  double one_handle_type0_lead_m = 0.04;
  /// The door opening from the map (door_opening.h), where the caller gives one (`run` always,
  /// for a scene with a door; `detect --door-opening`): a Type 1/2 answer whose grasp point lies
  /// more than door_opening_tolerance_m beyond either side of the opening becomes "unsure" (miss
  /// cause "door context"). The tolerance covers the map's error of the door's place across the
  /// wall (the suites' head prior: ±10 cm) and the grasp point's; a handle lies 5.5 cm or more
  /// inside the opening.
  bool door_opening_gate = true;
  double door_opening_tolerance_m = 0.10;

  // Shadow image (thesis 5.2.7, final solution).
  int image_size_px = 150;
  double image_scale_m_per_px = 0.0025;  ///< 150 px = 37.5 cm
  double image_plane_band_m = 0.015;     ///< points this close to the plane are door (black)
  bool extra_images = false;             ///< also the depth-height and hole images
  /// Also the height image (without the hole image): what an ensemble whose members read it
  /// (StackedEnsemble::needs_height) classifies on. `run`, `detect` and `evaluate` set it for such
  /// a model, `dataset` for `height_images: true`; extra_images implies it.
  bool height_image = false;
  /// Reflective patches (reflective_patches.cpp): a region without returns, enclosed in the image
  /// and ringed by a plane, into which a square this wide fits (a chrome push plate, a glass
  /// panel) is door the sensor cannot see, not a shadow: the shadow image paints it black, as
  /// door. Only the part the square fits into; a handle's hole joined to it stays white. Needs
  /// detect_specular (the plane image). 0: off (the thesis's image; the default until session
  /// 21). 0.10 since session 21: over dev and dev2 and two ensemble seeds, 18 false-positive
  /// views of 10,400 against 22 and 3,482 handles against 3,488; the handles beside chrome push
  /// plates answered Type 0 halved (26 → 12 and 26 → 13 of 100), 0.08 did worse (docs/ENSEMBLE.md).
  double shadow_fill_width_m = 0.10;

  // Handle geometry (beyond the thesis): the classifier sees the shadow image alone, so a Type 1
  // or 2 answer is accepted only for a candidate of a handle's measured size; others become
  // "unsure" (handle_geometry.h). The fixture catalogue's ranges: knobs 3.5–8 cm across on roses
  // of 3–9 cm, 3.3–13 cm off the door (7.3 cm by default); levers 8–20 cm long (horizontal), bars 15–60 cm
  // (vertical, clipped by the height band), both on 4–8 cm standoffs. A reflective knob's hole
  // is larger than the knob by the sensor's dropout halo, hence 13 cm. What they catch:
  // plane-edge slivers, coat hooks, door stops, switch plates, card readers, small reflective
  // blobs, reflections merged into holes larger than any knob, deadbolts (docs/PERFORMANCE.md).
  bool geometry_gate = true;
  /// Candidates that are never classified get no images: with the gate on, those of no handle's
  /// size (neither a knob's nor a lever's or bar's: 85–93% of the Type 0 candidates of the default
  /// and generated datasets, where classifying is most of a view's cost; answered Type 0 with the
  /// reason), and those out of the operating envelope. True: images for them too (the dataset
  /// builder, so that training data keeps every candidate).
  bool images_for_unclassified = false;
  /// Type 1: the smaller in-plane side at least this. 3 cm until session 28; 2.5 cm since, with
  /// a val split that holds the knob-sized look-alikes (docs/ENSEMBLE.md, "Session 28").
  double knob_min_width_m = 0.025;
  double knob_max_width_m = 0.13;    ///< Type 1: at most this wide (horizontal, in the door plane)
  /// Type 1 solid (organized clouds): the cluster's outermost layer, top_layer_m deep, at least
  /// this across on its smaller side (the "thumbturn check", session 19). A knob's ball or grip
  /// is; a deadbolt thumbturn's blade is not. Measured on the default dataset's train split
  /// (docs/ENSEMBLE.md, session 19): of 636 knob-sized Type 1 solids, 8 (1.3%) are narrower than
  /// 2 cm, median 3.7 cm; of 8 knob-sized thumbturns, 5. 0: off (before session 19).
  double knob_top_min_width_m = 0.02;
  double top_layer_m = 0.015;  ///< … the layer's depth below the top (the 98th percentile of its pixels)
  /// Type 1: at most this tall (vertical). Taller than wide: the head looks down on a knob that
  /// stands off the door, so its shadow image (a reflective knob's hole above all) stretches down
  /// the door by the knob's length times the view's elevation: chrome knobs measured 12.5–14.7 cm
  /// tall at 0.7 m (6–10 cm wide), while chrome levers answered as knobs are 14.8–16.5 cm wide.
  double knob_max_height_m = 0.17;
  /// Type 1 specular (a hole): the larger side at least this. The head looks down on a knob that
  /// stands 3–7 cm off the door, so its dropout joins the rose's and the knob's and is stretched
  /// by parallax: 9.4–12.9 cm for the catalogue's reflective knobs over 0.7–1.5 m and ±40°; a
  /// reflective deadbolt's (flat, ≤ 2.6 cm) 6.1–8.1 cm. Lower it for small reflective knobs.
  double specular_knob_min_length_m = 0.085;
  /// Type 1 specular (a hole): at least this many returns inside the hole's convex hull that lie
  /// hole_glint_min_height_m or more in front of its door plane (Candidate::glint_px). A chrome
  /// knob is convex: some point of it faces the sensor, and there it returns (the mirror
  /// direction, DESIGN.md) — a glint a few pixels across on its front. A flat reflective fitting
  /// (a card reader, a plate, a disc) faces the sensor everywhere or nowhere: it is a hole
  /// without a glint. 0: off.
  int knob_hole_min_glint_px = 0;
  double hole_glint_min_height_m = 0.03;  ///< … in front of the door plane by at least this
  double hole_glint_max_height_m = 0.15;  ///< … and at most this (nearer: something else in front)
  double lever_min_width_m = 0.07;   ///< Type 2: at least this wide (a lever) …
  double bar_min_height_m = 0.12;    ///< … or at least this tall (a pull bar)
  /// Type 1/2 solid candidates: their top this far off the plane. REEM's fingers need room behind
  /// a handle to close on it; the catalogue's handles stand 5–8 cm off (knobs as little as 3.3 cm
  /// at the extreme of their range); a deadbolt's thumbturn measured up to 3.9 cm at 1.5 m.
  double handle_min_depth_m = 0.04;
  /// A solid candidate whose pixel box comes within border_margin_px of the image's border runs
  /// out of view: its size is a lower bound, so the checks above cannot pass it (a wall handrail
  /// 0.6–2 m long cut to a lever's length by the image edge). Part of the geometry gate; organized
  /// clouds only. Holes touching the border are already dropped by the specular stage.
  bool border_gate = true;
  int border_margin_px = 2;

  // Operating envelope (beyond the thesis; operating_envelope.h): where the robot can be asked to
  // open a door. A candidate outside it is reported "out of envelope", never accepted, whatever
  // the classifier says: a real frame sees doors, posters and jambs 3–5 m away that no suite
  // trained or tuned the classifier on, and the robot would not reach for them from there.
  bool operating_envelope = true;
  /// Farthest grasp point from the camera, m. The suites' approach envelope reaches 2.0 m from
  /// the wall (sweep: 0.6–2.0 m, ±0.3 m, ±50°; the others 0.7–1.5 m), with the handle up to
  /// 0.44 m beside the door's centre (a 1.0 m door, 6 cm backset) at 0.85 m, seen from REEM's
  /// camera at 1.73 m, 3.5 cm behind the base: √(1.99² + 0.74² + 0.88²) = 2.30 m; plus 0.2 m for
  /// the door prior's, the localization's and the depth noise's error: 2.5 m.
  double max_range_m = 2.5;
  /// The heights handle grips take (DESIGN.md: 0.85–1.10 m; the generator draws handle centres
  /// there), widened by 5 cm each way (a pull bar's grasp point is anywhere along its span, the
  /// height band clips it): a candidate whose height cannot lie in it, even moved by the camera
  /// pose's uncertainty, is out of envelope.
  double envelope_min_height_m = 0.80;
  double envelope_max_height_m = 1.15;
  /// The camera pose's uncertainty, as a height error at range r: offset + r·tan(angle). The
  /// defaults are the suites' calibration error (extrinsics_error: 0.5°, 5 mm); raise them for a
  /// pose from --auto-level or a robot whose head is not calibrated.
  double pose_angle_uncertainty_rad = 0.5 * 3.14159265358979323846 / 180.0;
  double pose_offset_uncertainty_m = 0.005;
};

/// Reads parameters from YAML on top of the defaults.
DetectorParams load_detector_params(const std::filesystem::path& file);

}  // namespace doorsim::perception
