# linelocd, hardware profile: the Bumblebee XB3 on FireWire (libdc1394), the Biclops on a USB serial adapter,
# the wheel odometry on SocketCAN. Installed as /etc/lineloc/linelocd.yaml; edit the map, the camera
# calibration and the CAN frame layout for your robot, then `linelocd --config FILE --check`.
lineloc_daemon: 1
profile: hardware
map: maps/campus.yaml
# initial_pose: {x: 0.0, y: 0.0, sigma_xy: 5.0}   # metres; theta and sigma_theta in radians; absent = global
camera:
  source: dc1394                   # or dc1394:GUID (hex) to pick one camera
  description: cameras/xb3_sim.yaml  # replace with your calibration (lineloc calibrate) completed by hand
  classifier: classifier/camvid.yaml
  frame_timeout: 2.0
  view_attempts: 3
pantilt:
  port: /dev/ttyUSB0
  baud: 9600
  velocity: 90
  settle: 0.25
odometry:
  can:
    interface: can0
    frame_id: 0x181
    left:  {offset: 0, bytes: 4, endian: little, signed: true}
    right: {offset: 4, bytes: 4, endian: little, signed: true}
  ticks_per_metre: {left: 40000.0, right: 40000.0}
  track_width: 0.56
  timeout: 0.5
acquisition:
  stopped_speed: 0.02
  stopped_for: 0.5
  min_travel: 1.0
server:
  socket: /run/lineloc/lineloc.sock
  group: lineloc
  mode: "0660"
state:
  dir: /var/lib/lineloc
  period: 1.0
  warm_start: true
realtime:
  mlockall: true
  threads:
    odometry: {priority: 40}
    pantilt: {priority: 30}
    camera: {priority: 30}
    pose: {priority: 20}
    server: {priority: 15}          # carries each POSE to the clients
logging:
  level: info
