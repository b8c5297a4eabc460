# conbe-eyes: the eye simulator of thesis §3.1.2 (the thesis drew it with OpenGL on two small LCDs in
# the head). Subscribes `emotion`, `behavior`, `features/head`; publishes `eyes/image` (bgr8, both eyes
# side by side as a viewer sees them). Styles per emotion: docs/motion.md, "The eyes".

# px: one eye's image (one LCD)
eye_width_px: 240
eye_height_px: 240

# false: headless (eyes/image only, the embedded default); the robot's launch sets true
display: false
# with display: one window per LCD; eye: left | right | pair; position in px on the X screen
windows:
  - {name: conbe_eye_right, eye: right, x_px: 0, y_px: 0, fullscreen: false}
  - {name: conbe_eye_left, eye: left, x_px: 260, y_px: 0, fullscreen: false}

# Hz: window refresh (display only); eyes/image is rendered and published at most publish_hz (when
# an input changed the eyes) and at least min_publish_hz
refresh_hz: 30.0
publish_hz: 15.0
min_publish_hz: 2.0

# s (stamps): a blink every blink_period_s, lasting blink_duration_s (0 period: never)
blink_period_s: 4.0
blink_duration_s: 0.15
# s: the gaze returns to the centre once the object has been gone this long
gaze_timeout_s: 0.5
# fraction of the way to the object's direction the gaze moves per head frame, (0, 1]
gaze_smoothing: 0.5

# folder for a PNG of the eyes each time the expressed emotion changes (eyes_<seq>_<Emotion>.png);
# empty: none. The demo sets it to its output folder.
snapshot_dir: ""
