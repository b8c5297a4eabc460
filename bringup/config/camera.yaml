# conbe-camera: one process per camera (run twice: camera:=head and camera:=hand). Conbe-I's cameras
# (thesis §3.1): a CCD camera on the head and a web camera on the arm, 640x480.
camera: hand                # head | hand; publishes features/<camera>
frame_id: ""                # header.frame_id; empty: <camera>_camera
device: "0"                 # a device index (/dev/videoN), a video file or a URL (anything cv::VideoCapture opens)
width: 640                  # px; capture resolution (the vision library resizes to 80x60 first, §4.1.1.1)
height: 480                 # px
rate_hz: 30.0               # Hz; capture rate
loop: false                 # a file source starts again at its end
vision_config: vision.yaml  # the vision: block (Table 4.1 thresholds, 80x60, 4-8/4-9 calibration)
publish_image: false        # also publish a small bgr8 image on image/<camera> (Sensor QoS, best effort) for monitoring
image_width: 160            # px; monitoring image
image_height: 120           # px
record_dir: ""              # record what the camera sees into this folder in the dataset format (empty: off)
record_format: avi          # avi (MJPG) | png (lossless sequence)
