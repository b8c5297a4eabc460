# Vision (thesis §4.1.1): the settings of the vision library, shared by conbe-camera, conbe-replay
# and conbe-vision (--config). Every key is optional; the values below are the defaults.
vision:
  width_px: 80             # px; every frame is first resized to width x height, bicubic (§4.1.1.1: 80x60 via cvResize)
  height_px: 60            # px
  min_blob_area_px: 4      # px at width x height; smaller connected components are noise (labeling, §4.1.1.2; not in the thesis)
  opening_px: 2            # px at width x height; morphological opening (a opening_px square) of each class mask before counting and labeling: sensor noise (sigma 6 levels puts ~5 px specks in green and flesh) never makes a blob or a pixel ratio (not in the thesis; 1: off)
  opened_classes: [flesh, green]  # the classes opened: those whose saturation minimum (Table 4.1: 10 %, 18 %) noise on grey reaches; red (59 %) and blue (39 %) it does not, and red near hue 0 is itself speckled by noise (hue wraps to 350..360), which the opening would eat
  circle_fill_max: 0.85    # 1; a largest green blob covering less than this of its circle (Figs. 4-8/4-9, radius = larger box side / 2) is a partly hidden ball: (4-8, 4-9) take the circle's area pi r^2 as Pixel (not in the thesis)
  max_blobs: 8             # blobs reported per colour class, largest first (bound of Features.idl)
  moved_threshold_px: 1.0  # px at width x height; centroid change that counts as moved (§4.1.2.5 "unmoved"; not in the thesis)
  # Table 4.1. Hue: degrees, half-open [min, max) (a range with min > max wraps through 0; OpenCV's
  # 8-bit hue is degrees / 2). Saturation and value: minimum percentages.
  classes:
    red:   {hue_min_deg: 0,   hue_max_deg: 10,  saturation_min_pct: 59, value_min_pct: 20}  # Table 4.1
    flesh: {hue_min_deg: 10,  hue_max_deg: 30,  saturation_min_pct: 10, value_min_pct: 20}  # Table 4.1
    green: {hue_min_deg: 70,  hue_max_deg: 160, saturation_min_pct: 18, value_min_pct: 20}  # Table 4.1
    blue:  {hue_min_deg: 160, hue_max_deg: 240, saturation_min_pct: 39, value_min_pct: 39}  # Table 4.1
  # Feeling distance, eqs. (4-8, 4-9): Dist [cm] = log(Pixel / scale) / -rate, natural log.
  feeling_distance:
    calibration_width_px: 80   # px; resolution at which the thesis fitted (4-8, 4-9) (Pixel < 4800 = 80x60)
    calibration_height_px: 60  # px; blob areas at another resolution are scaled by the ratio of image areas
    far_scale_px: 3983.0       # px; eq. 4-8, used for 0 < Pixel < split_px
    far_rate_per_cm: 0.0682    # 1/cm; eq. 4-8
    near_scale_px: 7796.0      # px; eq. 4-9, used for split_px <= Pixel < 4800
    near_rate_per_cm: 0.1099   # 1/cm; eq. 4-9
    split_px: 1500             # px; where (4-8) hands over to (4-9)
