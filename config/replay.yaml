# linelocd, replay profile: a recorded session (lineloc sim, or linelocd --record) played through the daemon at
# its own pace (speed 1), faster (speed N) or as fast as possible (speed 0).
# Run: linelocd --config config/replay.yaml --socket /tmp/lineloc.sock --state-dir /tmp/lineloc-state
lineloc_daemon: 1
profile: replay
map: maps/campus.yaml
replay:
  session: /var/lib/lineloc/session  # a session v1 folder; its own map and initial pose are used
  speed: 1.0
  loops: 1
  from: auto
server:
  socket: /run/lineloc/lineloc.sock
  mode: "0660"
state:
  dir: /var/lib/lineloc
  warm_start: false
logging:
  level: info
