# Intel RealSense D435 (D4xx family): active stereo. Two IR imagers 50 mm apart match a window of
# the left image in the right one; an IR emitter between them projects a texture so that blank
# walls have something to match. Depth is referenced to the LEFT imager (the optical frame C), the
# right imager sits at +baseline along x of C. Sources:
#  [DS]  Intel RealSense D400 Series Product Family Datasheet (doc. 337029): D435 baseline 50 mm;
#        depth field of view 87° × 58°; depth output up to 1280 × 720 (640 × 480 and 848 × 480
#        modes); minimum depth distance (Min-Z) about 0.28 m at the maximum resolution (less at
#        lower ones); range "up to 10 m" (varies with calibration, scene and lighting); depth
#        RMS error under 2% at 2 m.
#  [TUN] Grunnet-Jepsen, Sweetser, Woodfill: "Tuning depth cameras for best performance" (Intel
#        white paper): depth RMS error = z² · subpixel / (focal_px · baseline), subpixel about
#        0.08 px for a well-textured target (0.05–0.1), focal_px = ½ x-resolution / tan(HFOV/2).
#        At 640 × 480 the D435's depth focal length is about 383 px (librealsense's reported
#        intrinsics; 615 px for the narrower D415 at the same size), so σz = 4.2 mm at 1 m,
#        16.7 mm at 2 m (0.8%: inside [DS]'s 2%), 37.6 mm at 3 m, 67 mm at 4 m.
#        Also [TUN]: the "invalid depth band" on the left of the depth image, f·b/z columns wide,
#        where the right imager does not see what the left one sees, and the same occlusion on the
#        left side of every near object; dark and textureless surfaces give fewer returns.
# The image itself stays the render's (REEM's head camera, 640 × 480 at 58° × 45°): the occlusion
# band is geometry (baseline over depth, in the render's pixels), while σz and the disparity steps
# use the D435's own 383 px focal length (stereo.focal_px). Every effect can be switched off.
name: realsense_d435
range: {enabled: true, min_m: 0.28, max_m: 10.0}   # [DS]: Min-Z ~0.28 m at max resolution; up to 10 m
stereo:
  enabled: true
  baseline_m: 0.050        # [DS]: D435 baseline 50 mm (D415: 55 mm)
  focal_px: 383.0          # [TUN] + librealsense: D435 depth fx at 640 × 480 (D415: ~615)
  subpixel_rms_px: 0.08    # [TUN]: typical subpixel RMS of the matcher on a textured surface
# No projector shadow: the emitter only adds texture (stereo works, more noisily, without it), so
# the occlusion that removes depth is the right imager's (stereo above), not the emitter's.
projector_shadow: {enabled: false}
# Chrome and polished metal: passive stereo matches the reflected scene at the wrong depth or not
# at all and the emitter's dots reflect away; modelled as for structured light (qualitative, as
# in xtion.yaml), not measured on a D435.
specular: {enabled: true, chrome_cone_deg: 5.0, brushed_dropout_head_on: 0.05, brushed_dropout_grazing: 0.9}
grazing: {enabled: true, max_angle_deg: 80.0}   # as xtion.yaml (qualitative)
thin: {enabled: true, min_size_px: 2}           # as xtion.yaml: the matching window is several px wide
# σz from stereo above (a, b, z0 are derived: 0, subpixel_rms_px / (focal_px · baseline_m), 0);
# the grazing term is Nguyen's, kept as a stand-in: [TUN] says oblique surfaces match worse but
# gives no formula.
axial_noise: {enabled: true, grazing_term_m: 0.0001, grazing_from_deg: 60.0}
# Edges: window matching fattens foreground edges by about half a window; no published σL for the
# D4xx, so the Kinect's (Nguyen 2012) is the stand-in.
lateral_noise: {enabled: true, sigma0_px: 0.8, slope_px: 0.035, edge_jump_m: 0.02}
# Disparity resolved to 1/32 px (the D4 vision processor's 5 fractional disparity bits, as
# librealsense's advanced-mode depth table reports it; an assumption, not in [DS]). Its step is
# small next to the 0.08 px RMS: 6.5 mm at 2 m against σz 16.7 mm.
quantization: {enabled: true, subpixel: 32}
# Correlated noise: window matching correlates neighbours as on the Kinect. No D435 frame has been
# measured yet, so the Kinect's filter is the stand-in and no targets are set (sensor-check then
# skips the autocorrelation rows); fit it with `doorsim sensor-compare --real YOUR_D435_FRAME.pcd`.
correlated_noise: {enabled: true, row_pole: 0.60, row_passes: 3, col_pole: 0.60, col_passes: 2}
# Dark surfaces: black paint reflects about 5% of the emitter's near-IR (as xtion.yaml) and has no
# texture of its own, so the matcher has little to work with ([TUN]: dark and textureless surfaces
# give fewer returns). Same signal model and threshold as xtion.yaml (chosen, not measured):
# calibrate min_signal on a dark patch with sensor-compare.
dark: {enabled: true, albedo: 0.05, min_signal: 0.0125}
