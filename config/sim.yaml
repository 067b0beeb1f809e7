# linelocd, sim profile: every device simulated on the campus map. The real drivers talk to separate simulated
# devices: the Biclops on a pseudo-terminal, the wheel odometry on a unix-socket CAN bus, and a camera that
# renders the world (buildings and trees) at the robot's true pose and the head's true angles.
# Run: linelocd --config config/sim.yaml --socket /tmp/lineloc.sock --state-dir /tmp/lineloc-state
lineloc_daemon: 1
profile: sim
map: maps/campus.yaml              # relative paths: beside this file, then the data directory
seed: 1
camera:
  source: sim-render
  description: cameras/xb3_sim.yaml
  classifier: classifier/camvid.yaml
  frame_timeout: 10.0              # rendering a view takes about a second on two cores
pantilt:
  port: sim                        # the simulated head's pty
  velocity: 120
  settle: 0.25
odometry:
  can:
    interface: sim                 # the simulated bus (a unix: socket in the state directory)
    frame_id: 0x181
    left:  {offset: 0, bytes: 4, endian: little, signed: true}
    right: {offset: 4, bytes: 4, endian: little, signed: true}
  ticks_per_metre: {left: 40000.0, right: 40000.0}
  track_width: 0.56
  timeout: 0.5
acquisition:
  stopped_for: 0.5
  min_travel: 1.0
server:
  socket: /run/lineloc/lineloc.sock
  mode: "0660"
state:
  dir: /var/lib/lineloc
  period: 1.0
# The path a CAN frame takes to a client's POSE runs SCHED_FIFO (when the kernel allows; otherwise a note in
# STATUS), so the simulated camera's renders and the stereo that share the two cores cannot delay it. The
# camera, pan-tilt and stereo threads stay SCHED_OTHER here: rendering a view is seconds of CPU.
realtime:
  threads:
    odometry: {priority: 40}
    pose: {priority: 20}
    server: {priority: 15}
logging:
  level: info
sim:
  seed: 1
  scans: 30
  spacing: 5.0
  stand_time: 40.0                 # seconds at each stop: a sweep of six rendered views must fit, on a busy machine too
  trees: true
  map_errors: true
  start_sigma: 5.0
