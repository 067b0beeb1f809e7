"""`lineloc ui` over real HTTP (issue 6, acceptance 4): see ui_api.sh. Standard library only."""
import argparse
import hashlib
import http.client
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ap = argparse.ArgumentParser()
for name in ("linelocd", "lineloc", "src", "shared", "work"):
    ap.add_argument("--" + name, required=True)
args = ap.parse_args()
for name in ("linelocd", "lineloc", "src", "shared", "work"):
    setattr(args, name, os.path.abspath(getattr(args, name)))
procs = []
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def start_ui(*extra, map_file=None, socket_path=None):
    cmd = [args.lineloc, "ui", "--port", "0"]
    if map_file:
        cmd += ["--map", map_file]
    cmd += ["--socket", socket_path or os.path.join(args.work, "absent.sock")] + list(extra)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    procs.append(p)
    line = p.stdout.readline()
    m = re.match(r"lineloc ui: http://(\S+):(\d+)/", line)
    if not m:
        raise SystemExit("ui did not start: %r %s" % (line, p.stderr.read()))
    token = None
    if "--bind" in extra or "--token" in extra:
        t = p.stdout.readline()
        token = t.split("token: ", 1)[1].strip() if t.startswith("token: ") else None
    return p, int(m.group(2)), token


def request(port, method, path, body=None, headers=None, timeout=30):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    c.request(method, path, body=body, headers=headers or {})
    r = c.getresponse()
    data = r.read()
    c.close()
    try:
        j = json.loads(data) if data else None
    except ValueError:
        j = None
    return r.status, j, data


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


try:
    campus = os.path.join(args.work, "campus.yaml")
    shutil.copy(os.path.join(args.src, "config/maps/campus.yaml"), campus)
    ui, port, _ = start_ui(map_file=campus)

    print("== info, static files, map round trip")
    st, info, _ = request(port, "GET", "/api/info")
    check(st == 200 and info["map_file"] == "campus.yaml" and info["read_only"] is False
          and info["token_required"] is False, "GET /api/info: %s" % info)
    st, _, page = request(port, "GET", "/")
    check(st == 200 and b"<html" in page.lower(), "GET / serves ui/index.html")
    st, original, _ = request(port, "GET", "/api/map")
    check(st == 200 and original["lineloc_map"] == 1 and len(original["polygons"]) > 100,
          "GET /api/map: %d polygons" % len(original["polygons"]))
    edited = dict(original)
    edited["polygons"] = original["polygons"][:-1]
    edited["segments"] = [[0, 0, 12.5, 3.25]]
    before = open(campus, "rb").read()
    st, j, _ = request(port, "PUT", "/api/map", json.dumps(edited), {"Content-Type": "application/json"})
    check(st == 200 and j == {"ok": True, "polygons": len(edited["polygons"]), "segments": 1}, "PUT valid edit: %s" % j)
    st, back, _ = request(port, "GET", "/api/map")
    check(st == 200 and len(back["polygons"]) == len(edited["polygons"]) and back["segments"] == [[0, 0, 12.5, 3.25]],
          "GET returns the edit")
    check(open(campus + ".prev", "rb").read() == before, "campus.yaml.prev holds the previous file")
    st, vis, _ = request(port, "GET", "/api/visible?x=6&y=-5&range=30")
    check(st == 200 and [0, 0, 12.5, 3.25] in vis["segments"], "GET /api/visible sees the new free segment")

    print("== bad inputs: refused, map bytes unchanged")
    h0 = digest(campus)
    prev0 = digest(campus + ".prev")
    bad = [
        ("malformed JSON", "PUT", "/api/map", '{"lineloc_map":1,"segments":[[0,0,1', {}, 400, None),
        ("malformed YAML", "PUT", "/api/map", "lineloc_map: [1\n", {}, 400, None),
        ("map that does not validate", "PUT", "/api/map",
         json.dumps({"lineloc_map": 1, "polygons": [{"points": [[0, 0], [1, 0], [1, 1]]},
                                                      {"points": [[0, 0], [1, 1]]}]}), {}, 422, "polygons[1]"),
        ("unknown key", "PUT", "/api/map", '{"lineloc_map":1,"walls":[]}', {}, 422, None),
        ("oversized map body (33 MiB)", "PUT", "/api/map", b" " * (33 << 20), {}, 413, None),
        ("oversized set_pose body", "POST", "/api/set_pose", b"{" + b" " * (70 << 10) + b"}", {}, 413, None),
        ("cross-origin write", "PUT", "/api/map", json.dumps(edited), {"Origin": "http://evil.example"}, 403, None),
        ("import of garbage", "POST", "/api/import", b"not a map at all", {}, 422, None),
        ("import with a bad bbox", "POST", "/api/import?bbox=1,2,3", b"{}", {}, 400, None),
    ]
    for what, method, path, body, headers, want, element in bad:
        st, j, _ = request(port, method, path, body, headers)
        ok = st == want and isinstance(j, dict) and j.get("error")
        if element:
            ok = ok and j.get("element") == element and isinstance(j.get("line"), int)
        check(ok, "%s -> %d %s" % (what, st, (j or {}).get("error", "")[:100]))
    for path in ("/../campus.yaml", "/%2e%2e/campus.yaml", "/%2E%2E%2Fcampus.yaml", "//etc/passwd",
                 "/..%2f..%2fetc/passwd", "/js/../../etc/passwd", "/%00index.html", "/.hidden"):
        st, j, data = request(port, "GET", path)
        check(st == 404 and b"root:" not in data and b"lineloc_map" not in data, "static %s -> %d" % (path, st))
    for method, path, body in (("GET", "/api/map", None), ("PUT", "/api/map", json.dumps(edited))):
        st, j, _ = request(port, method, path, body, {"Host": "rebound.example:%d" % port})
        check(st == 403 and "Host" in j["error"], "loopback server, foreign Host: %s %s -> %d" % (method, path, st))
    check(digest(campus) == h0 and digest(campus + ".prev") == prev0, "map and .prev bytes unchanged")

    print("== import")
    temp_before = {d for d in os.listdir(tempfile.gettempdir()) if d.startswith("lineloc-ui.")}
    geojson = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "id": "b%d" % i, "properties": {"building": "yes", "height": 9},
         "geometry": {"type": "Polygon", "coordinates": [[[-77.08 + i * 1e-3, -12.05], [-77.0795 + i * 1e-3, -12.05],
                                                          [-77.0795 + i * 1e-3, -12.0495], [-77.08 + i * 1e-3, -12.05]]]}}
        for i in range(3)] + [{"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [0, 0]}}]}
    st, j, _ = request(port, "POST", "/api/import?origin=-12.05,-77.08", json.dumps(geojson))
    check(st == 200 and j["counts"]["buildings"] == 3 and j["counts"]["skipped_unsupported"] == 1
          and len(j["map"]["polygons"]) == 3 and j["map"]["origin"] == {"lat": -12.05, "lon": -77.08},
          "POST /api/import GeoJSON: %s" % (j or {}).get("counts"))
    check(digest(campus) == h0, "import does not save")
    osm = os.path.join(args.shared, "data/osm/unmsm_campus_lima.osm")
    if os.path.exists(osm):
        st, j, _ = request(port, "POST", "/api/import", open(osm, "rb").read(), timeout=120)
        check(st == 200 and j["counts"]["buildings"] > 100 and len(j["map"]["polygons"]) >= j["counts"]["buildings"],
              "POST /api/import campus OSM: %s" % (j or {}).get("counts"))
    else:
        print("skip the campus OSM import: %s is absent" % osm)

    temp_after = {d for d in os.listdir(tempfile.gettempdir()) if d.startswith("lineloc-ui.")}
    check(temp_after <= temp_before, "the uploads' private folders are removed")

    print("== live stream without a daemon")
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    c.request("GET", "/api/live")
    r = c.getresponse()
    first = r.readline().decode()
    check(r.status == 200 and r.getheader("Content-Type", "").startswith("text/event-stream")
          and json.loads(first[len("data: "):]) ["daemon"] == "absent", "GET /api/live says absent: %s" % first[:80])
    c.close()
    st, j, _ = request(port, "POST", "/api/global")
    check(st == 502 and "cannot connect" in j["error"], "POST /api/global without a daemon -> 502")

    print("== --read-only, token on a non-loopback bind, port in use")
    ro, ro_port, _ = start_ui("--read-only", map_file=campus)
    for method, path, body in (("PUT", "/api/map", json.dumps(edited)), ("POST", "/api/import", json.dumps(geojson)),
                               ("POST", "/api/global", None), ("POST", "/api/set_pose", '{"x":1,"y":2}')):
        st, j, _ = request(ro_port, method, path, body)
        check(st == 403 and "read-only" in j["error"], "--read-only: %s %s -> %d" % (method, path, st))
    tok, tok_port, token = start_ui("--bind", "0.0.0.0", map_file=campus)
    check(token is not None and re.fullmatch(r"[0-9a-f]{32}", token or "") is not None, "a random token is printed")
    st, j, _ = request(tok_port, "PUT", "/api/map", json.dumps(edited))
    check(st == 401 and "X-Lineloc-Token" in j["error"], "non-loopback bind, write without the token -> 401")
    st, j, _ = request(tok_port, "PUT", "/api/map", json.dumps(edited), {"X-Lineloc-Token": "0" * 32})
    check(st == 401, "non-loopback bind, wrong token -> 401")
    st, info, _ = request(tok_port, "GET", "/api/info")
    check(st == 200 and info["token_required"] is True, "reads need no token; info says token_required")
    check(digest(campus) == h0, "map bytes unchanged after the refused writes")
    st, j, _ = request(tok_port, "PUT", "/api/map", json.dumps(edited), {"X-Lineloc-Token": token})
    check(st == 200, "with the token the write goes through")
    busy = subprocess.run([args.lineloc, "ui", "--port", str(port)], capture_output=True, text=True, timeout=10)
    check(busy.returncode == 1 and "cannot bind 127.0.0.1:%d: Address already in use" % port in busy.stderr,
          "port in use: %s" % busy.stderr.strip())
    bad_opt = subprocess.run([args.lineloc, "ui", "--bind", "example.org"], capture_output=True, text=True)
    check(bad_opt.returncode == 2 and "--bind example.org" in bad_opt.stderr, "bad --bind: %s" % bad_opt.stderr.strip())
    nomap, nomap_port, _ = start_ui()
    st, j, _ = request(nomap_port, "GET", "/api/map")
    check(st == 404, "no --map: GET /api/map -> 404")
    st, j, _ = request(nomap_port, "PUT", "/api/map", json.dumps(edited))
    check(st == 409 and j["error"] == "no --map file given", "no --map: PUT -> 409")
    fresh = os.path.join(args.work, "new.yaml")
    fresh_ui, fresh_port, _ = start_ui(map_file=fresh)
    st, _, _ = request(fresh_port, "GET", "/api/map")
    check(st == 404, "a --map file that does not exist yet: GET -> 404")
    st, _, _ = request(fresh_port, "PUT", "/api/map", json.dumps(edited))
    check(st == 200 and os.path.exists(fresh) and not os.path.exists(fresh + ".prev"), "the first PUT creates it")

    print("== live stream with linelocd (replay)")
    session = os.path.join(args.work, "session")
    subprocess.run([args.lineloc, "sim", "--map", os.path.join(args.src, "config/maps/campus.yaml"), "--scans", "6",
                    "--seed", "3", "--out", session], check=True, stdout=subprocess.DEVNULL)
    profile = os.path.join(args.work, "replay.yaml")
    with open(profile, "w") as f:
        f.write("lineloc_daemon: 1\nprofile: replay\nmap: %s\nreplay: {session: %s, speed: 1.0}\n"
                "state: {dir: %s, period: 0.5, warm_start: false}\n"
                % (os.path.join(args.src, "config/maps/campus.yaml"), session, os.path.join(args.work, "state")))
    os.makedirs(os.path.join(args.work, "state"), exist_ok=True)
    sock = os.path.join(args.work, "d.sock")
    live_ui, live_port, _ = start_ui(socket_path=sock)
    # A browser that never reads its stream: the relay must go on serving the one that does.
    stalled = http.client.HTTPConnection("127.0.0.1", live_port, timeout=60)
    stalled.request("GET", "/api/live")
    stalled_response = stalled.getresponse()
    c = http.client.HTTPConnection("127.0.0.1", live_port, timeout=60)
    c.request("GET", "/api/live")
    r = c.getresponse()
    seen = {}
    daemon = subprocess.Popen([args.linelocd, "--config", profile, "--socket", sock],
                              stdout=subprocess.DEVNULL, stderr=open(os.path.join(args.work, "daemon.log"), "w"))
    procs.append(daemon)
    deadline = time.time() + 90
    while time.time() < deadline and not ("POSE" in seen and "STATUS" in seen and "connected" in seen):
        if daemon.poll() is not None:
            print(open(os.path.join(args.work, "daemon.log")).read())
            break
        line = r.readline().decode()
        if not line.startswith("data: "):
            continue
        m = json.loads(line[len("data: "):])
        seen.setdefault(m["class"], m)
        if m["class"] == "UI" and m.get("daemon"):
            seen.setdefault(m["daemon"], m)
    check("absent" in seen and "connected" in seen, "UI events: absent, then connected")
    check("VERSION" in seen, "VERSION relayed: %s" % seen.get("VERSION"))
    check("POSE" in seen and "x" in seen["POSE"], "POSE relayed (beside a stream nobody reads): %s" % str(seen.get("POSE"))[:100])
    check("STATUS" in seen, "STATUS relayed (the relay asks every second)")
    st, j, _ = request(live_port, "POST", "/api/set_pose", '{"x":1,"y":2,"theta":0.5}')
    check(st == 200 and j == {"ok": True}, "POST /api/set_pose forwarded: %d %s" % (st, j))
    st, j, _ = request(live_port, "POST", "/api/set_pose", '{"x":1}')
    check(st == 400, "set_pose without y -> 400")
    daemon.terminate()
    daemon.wait(timeout=10)
    deadline = time.time() + 10
    gone = False
    while time.time() < deadline and not gone:
        line = r.readline().decode()
        gone = line.startswith("data: ") and '"daemon":"absent"' in line
    check(gone, "the stream says absent once the daemon stops")
    c.close()
    stalled.close()
finally:
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=5)
        except subprocess.TimeoutExpired:
            p.kill()
ui_rc = [p.returncode for p in procs[:1]]
check(ui_rc == [0], "lineloc ui exits 0 on SIGTERM (rc %s)" % ui_rc)
if failures:
    print("ui_api: %d FAILED" % len(failures))
    sys.exit(1)
print("ui_api: all passed")
