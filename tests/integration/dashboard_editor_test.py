#!/usr/bin/env python3
"""The dashboard's mission editor, driven in headless Chromium as a person
would: `umbra launch --dashboard 0`, the page opened with the token, an
observer dragged on the map with the mouse, Publish clicked. A new mission
version must follow with the observer where it was dropped, and the team
must converge where `umbra simulate` of that mission (from the positions at
the change, as recorded in missions/) ends; a bad k2 typed into the page must
be refused with the reason shown and nothing published; "Stop the run" must
end the launch. Chromium is driven over the DevTools
protocol on a pipe (--remote-debugging-pipe), so it opens no port.

  dashboard_editor_test.py UMBRA_BINARY SCENARIO.yaml DOMAIN

Exit 0 pass, 1 fail, 77 skip (no Chromium installed).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

# The browser needs the page's server: the whole test runs in a network
# namespace of its own where it can, so nothing it tries leaves this machine.
if not os.environ.get("UMBRA_EDITOR_NETNS") and subprocess.run(["unshare", "-n", "true"]).returncode == 0:
    os.execvp("unshare", ["unshare", "-n", "env", "UMBRA_EDITOR_NETNS=1", "bash", "-c",
                          'ip link set lo up && exec "$0" "$@"', sys.executable, *sys.argv])

umbra, scenario, domain = sys.argv[1:4]
browser = next((shutil.which(b) for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)), None)
if browser is None:
    print("SKIP: no chromium found on PATH")
    sys.exit(77)

work = tempfile.mkdtemp(prefix="umbra-dashboard-editor.")
failures = []


def fail(what):
    print("FAIL:", what)
    failures.append(what)


def wait_for(condition, within_s, what):
    """Polls `condition` every 0.1 s until it is true, for at most within_s."""
    deadline = time.time() + within_s
    while time.time() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.1)
    fail(what)
    return None


def get(url):
    with urllib.request.urlopen(url, timeout=5) as r:
        return json.load(r)


class DevTools:
    """The DevTools protocol over Chromium's pipe: fd 3 in, fd 4 out, NUL-separated JSON."""

    def __init__(self):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        os.set_inheritable(to_browser_r, True)
        os.set_inheritable(from_browser_w, True)
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--remote-debugging-pipe",
                 "--window-size=1400,1000", f"--user-data-dir={work}/profile"]

        def pipes():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.process = subprocess.Popen([browser, *flags, "about:blank"], pass_fds=(3, 4), preexec_fn=pipes,
                                        stdout=subprocess.DEVNULL, stderr=open(f"{work}/chromium.log", "w"))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer, self.next_id, self.session = b"", 0, None

    def call(self, method, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if self.session:
            message["sessionId"] = self.session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        while True:
            while b"\0" not in self.buffer:
                chunk = os.read(self.from_browser, 1 << 16)
                if not chunk:
                    raise RuntimeError("chromium closed the DevTools pipe")
                self.buffer += chunk
            raw, self.buffer = self.buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})

    def open(self, url):
        target = self.call("Target.createTarget", url=url)["targetId"]
        self.session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]

    def js(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression[:60]}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def mouse(self, kind, x, y):
        self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", clickCount=1)

    def close(self):
        self.process.kill()
        self.process.wait()


# A long hold: the run ends by the page's Stop, after the comparison.
launch = subprocess.Popen([umbra, "launch", scenario, "--out", f"{work}/run", "--quiet", "--dashboard", "0",
                           "--hold", "1000"],
                          env={**os.environ, "UMBRA_DOMAIN": domain}, stdout=open(f"{work}/launch.out", "w"),
                          stderr=subprocess.PIPE, text=True)
url = None
for line in launch.stderr:
    if line.startswith("dashboard: http://127.0.0.1:"):
        url = line.split(" ", 1)[1].strip()
        break
base = url.split("/?")[0]
threading_stderr = subprocess.Popen(["cat"], stdin=launch.stderr, stdout=open(f"{work}/launch.err", "w"))
browser_tools = DevTools()
try:
    wait_for(lambda: (get(base + "/api/frame") or {}).get("t", 0) >= 3, 60, "the run never reached t = 3 s")
    first = get(base + "/api/mission")
    browser_tools.open(url)
    # Until the page has loaded there is no body (null, not an error).
    wait_for(lambda: browser_tools.js("document.body && document.body.getAttribute('data-ready')") == "1", 30,
             "the page never drew")

    # Where the first observer is on the page, in CSS pixels, and metres per pixel.
    mean = first["avoid"][0]["mean"]
    where = browser_tools.js("""(function () {
        var m = %s, c = document.createElement('canvas'), M = UmbraMap(c, m.region, 640);
        var r = document.getElementById('map').getBoundingClientRect();
        return [r.left + M.X(m.avoid[0].mean), r.top + M.Y(m.avoid[0].mean), M.pxPerM];
    })()""" % json.dumps(first))
    x, y, px_per_m = where
    # Drag it 0.5 m right and 0.5 m up (y down on the page), in steps, as a hand would.
    dx, dy = 0.5 * px_per_m, -0.5 * px_per_m
    browser_tools.mouse("mousePressed", x, y)
    for k in range(1, 11):
        browser_tools.mouse("mouseMoved", x + dx * k / 10, y + dy * k / 10)
    browser_tools.mouse("mouseReleased", x + dx, y + dy)
    state = browser_tools.js("document.getElementById('mission-state').textContent")
    if "edited" not in state:
        fail(f"the drag did not edit the mission (state '{state}')")
    browser_tools.js("document.getElementById('publish').click()")
    second = wait_for(lambda: (lambda m: m if m["version"] > first["version"] else None)(get(base + "/api/mission")),
                      30, "Publish made no new mission version")
    if second:
        moved = second["avoid"][0]["mean"]
        error = max(abs(moved[0] - mean[0] - 0.5), abs(moved[1] - mean[1] - 0.5))
        print(f"observer {mean} dragged to {moved} (0.5 m, 0.5 m asked; {error:.3f} m off, "
              f"a pixel is {1 / px_per_m:.3f} m)")
        if error > 2.0 / px_per_m:
            fail(f"the observer landed {error:.3f} m from where it was dropped")
        wait_for(lambda: all(r["version"] == second["version"] and r["state"] == "live"
                             for r in get(base + "/api/frame")["robots"]), 30,
                 "not every agent took the published mission")

    # A bad k2 typed into the page: refused, the reason shown, nothing published.
    browser_tools.js("""(function () { var k2 = document.getElementById('k2');
        k2.value = '-1'; k2.dispatchEvent(new Event('change')); document.getElementById('publish').click(); })()""")
    shown = wait_for(lambda: browser_tools.js("document.getElementById('mission-error').textContent"), 15,
                     "the page showed no reason for the refused k2")
    if shown and "k2" not in shown:
        fail(f"the page's reason does not name k2: '{shown}'")
    if get(base + "/api/mission")["version"] != (second or first)["version"]:
        fail("a refused mission was published")
    errors = browser_tools.js("document.body.getAttribute('data-errors')")
    if errors:
        fail(f"script errors in the page: {errors}")

    # The team converges where simulate of the published mission ends.
    if second:
        done = wait_for(lambda: (lambda f: f if f["converged"] and f["version"] == second["version"] else None)(
            get(base + "/api/frame")), 150, "the team never converged on the published mission")
        recorded = f"{work}/run/missions/v{second['version']}.yaml"
        subprocess.run([umbra, "simulate", recorded, "--out", f"{work}/sim", "--quiet"], check=True,
                       stdout=subprocess.DEVNULL)
        simulated = {a["id"]: a["final"] for a in json.load(open(f"{work}/sim/summary.json"))["agents"]}
        if done:
            region = second["region"]
            diameter = max(((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) ** 0.5 for p in region for q in region)
            worst = max(((r["x"] - simulated[r["id"]][0]) ** 2 + (r["y"] - simulated[r["id"]][1]) ** 2) ** 0.5
                        for r in done["robots"])
            print(f"converged {worst * 1e3:.2f} mm from simulate of the published mission "
                  f"(bound {1e3 * 1e-3 * diameter:.1f} mm)")
            if worst > 1e-3 * diameter:
                fail(f"the team ended {worst:.4f} m from simulate of the published mission")

    # "Stop the run" ends the launch, outputs written.
    browser_tools.js("document.getElementById('stop-run').click()")
    try:
        launch.wait(timeout=60)
    except subprocess.TimeoutExpired:
        fail("Stop the run did not end the launch")
    if not os.path.exists(f"{work}/run/summary.json") or not os.path.exists(f"{work}/run/missions/missions.csv"):
        fail("the stopped run lacks summary.json or missions/missions.csv")
finally:
    browser_tools.close()
    if launch.poll() is None:
        launch.send_signal(2)
        launch.wait()
    threading_stderr.wait()
    if not failures:
        shutil.rmtree(work, ignore_errors=True)
print("FAIL" if failures else "PASS", f"(work in {work})" if failures else "")
sys.exit(1 if failures else 0)
