#!/usr/bin/env python3
"""Opens `grasp report` pages in headless Chromium (through chromedriver, W3C WebDriver) and
prints one JSON object per page, one per line:

  {"page": PATH, "ready": bool, "seconds": S, "error": null or why not ready,
   "console": [{"level": ..., "message": ...}, ...],
   "elements": [{"tag": ..., "id": ..., "class": ..., <data-* attributes>}, ...]}

`ready` is whether the page set document.body.dataset.ready = "1" within --timeout seconds of
the start of its loading: the bound is per page and covers the loading (the session's page-load
timeout) and the wait for the flag, which is a MutationObserver in the page (no polling, no
fixed sleeps). A page that logs a SEVERE console entry before getting ready is not waited for.
`error` says why a page is not ready (also printed to stderr with the page's name); after a
page that did not finish loading, the browser is started again for the next page, which is
otherwise loaded in the same browser session as the others. `seconds` is the page's time from
the start of its loading to the report. `elements` lists every canvas, svg and table with its
data-* attributes (what the page script recorded it drew). With --drag, every canvas of class
"rotatable" is first dragged with the mouse (W3C actions), and "dragged" lists their ids. With
--click SELECTOR (repeatable), the first element matching each CSS selector is clicked (W3C
element click) before the report, in order; "clicked" lists the selectors that matched. With
--click-pick CANVAS_ID (repeatable), that canvas is then clicked at the point its data-pick-x and
data-pick-y name (what data-pick-grasp says a click there picks); "picked" lists those clicks.
After the drags and the clicks the check waits for two animation frames of the page (its
redraws are requested for the next frame). With --resize W,H the window is then resized (the
page's views follow it). With --screenshot DIR, the page's viewport and its
#view-3d canvas are saved as PNG files into DIR and "screenshots" gives each one's size and
number of distinct colours (its pixels decoded with zlib).

WebGL runs in software (SwiftShader), which newer Chromium enables only when asked (CHROME_ARGS).

Exit code 0 when every page got ready without SEVERE or WARNING console entries, 1 otherwise,
2 for bad usage; when Chromium or chromedriver is missing it prints "SKIPPED: ..." and exits 0.
Python 3 standard library only.
"""

import argparse
import base64
import json
import os
import pathlib
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
import zlib

# WebGL through SwiftShader (software), which Chromium 12x and later enable only when asked;
# a window 1200 pixels wide (the pages' 3-D views fill its width)
CHROME_ARGS = ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader",
               "--enable-unsafe-swiftshader", "--window-size=1200,900"]

COLLECT_SCRIPT = """
return Array.from(document.querySelectorAll('canvas, svg, table')).map(function (e) {
  var out = {tag: e.tagName.toLowerCase(), id: e.id || null, 'class': e.getAttribute('class')};
  for (var key in e.dataset) out[key] = e.dataset[key];
  return out;
});
"""


# resolves true when the page has set its ready flag, false after arguments[0] ms
WAIT_READY_SCRIPT = """
var limit = arguments[0], done = arguments[arguments.length - 1];
function ready() { return !!document.body && document.body.dataset.ready === '1'; }
if (ready()) { done(true); return; }
var observer = new MutationObserver(function () {
  if (ready()) { observer.disconnect(); done(true); }
});
observer.observe(document.documentElement, {attributes: true, childList: true, subtree: true,
                                            attributeFilter: ['data-ready']});
setTimeout(function () { observer.disconnect(); done(ready()); }, limit);
"""

# resolves after two animation frames: a redraw requested for the next frame has run
WAIT_FRAMES_SCRIPT = """
var done = arguments[arguments.length - 1];
requestAnimationFrame(function () { requestAnimationFrame(function () { done(true); }); });
"""


class DriverError(RuntimeError):
    """A WebDriver command's error: `code` is its W3C error code ("timeout", ...)."""

    def __init__(self, code, message):
        RuntimeError.__init__(self, message)
        self.code = code


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Driver:
    """A chromedriver process and one browser session."""

    def __init__(self, chromedriver, chromium, page_timeout, start_timeout=60):
        # the page-load and script timeouts of the session bound each command; an HTTP
        # request waits a little longer, so that the driver's own timeout answers first
        self.http_timeout = page_timeout + 30
        self.session = None
        self.browser_pid = None
        self.process = None
        # a port taken between free_port() and chromedriver's bind: try another
        for attempt in range(3):
            self.port = free_port()
            self.base = "http://127.0.0.1:%d" % self.port
            self.process = subprocess.Popen([chromedriver, "--port=%d" % self.port],
                                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if self.wait_listening(start_timeout):
                break
            self.close()
        else:
            raise RuntimeError("chromedriver did not start")
        timeouts_ms = {"pageLoad": int(page_timeout * 1000), "script": int(page_timeout * 1000)}
        capabilities = {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium, "args": CHROME_ARGS},
            "goog:loggingPrefs": {"browser": "ALL"},
            "timeouts": timeouts_ms,
        }
        try:
            value = self.request("POST", "/session",
                                 {"capabilities": {"alwaysMatch": capabilities}},
                                 timeout=start_timeout + 30)
        except Exception:
            self.close()
            raise
        self.session = value["sessionId"]
        self.browser_pid = value.get("capabilities", {}).get("goog:processID")

    def wait_listening(self, timeout):
        """Whether this driver process answers /status as ready within `timeout` seconds."""
        deadline = time.monotonic() + timeout
        while self.process.poll() is None and time.monotonic() < deadline:
            try:
                if self.request("GET", "/status", timeout=5).get("ready"):
                    return self.process.poll() is None  # ours, not another one on the port
            except (urllib.error.URLError, ConnectionError, OSError, DriverError):
                pass
            time.sleep(0.1)
        return False

    def request(self, method, path, body=None, timeout=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(request, timeout=timeout or self.http_timeout) as response:
                return json.loads(response.read().decode()).get("value")
        except urllib.error.HTTPError as e:
            detail = e.read().decode(errors="replace")
            try:
                value = json.loads(detail)["value"]
                code, detail = value["error"], value.get("message", detail)
            except (ValueError, KeyError, TypeError):
                code = "unknown error"
            raise DriverError(code, "%s %s: HTTP %d: %s" % (method, path, e.code,
                                                            detail.splitlines()[0][:300]))

    def command(self, method, path, body=None, timeout=None):
        return self.request(method, "/session/%s%s" % (self.session, path), body, timeout)

    def execute(self, script):
        return self.command("POST", "/execute/sync", {"script": script, "args": []})

    def execute_async(self, script, *args):
        return self.command("POST", "/execute/async", {"script": script, "args": list(args)})

    def console(self):
        """The browser's console entries since the last call."""
        return [{"level": entry.get("level"), "message": entry.get("message")}
                for entry in self.command("POST", "/se/log", {"type": "browser"}) or []]

    def close(self):
        """Ends the session and the driver; a browser that did not quit is killed (it would go
        on running a page's script, loading the machine)."""
        try:
            if self.session:
                self.command("DELETE", "", timeout=10)
                self.browser_pid = None
        except (RuntimeError, urllib.error.URLError, OSError):
            pass
        if self.browser_pid:
            try:
                os.kill(self.browser_pid, signal.SIGKILL)
            except OSError:
                pass
        self.session = self.browser_pid = None
        if self.process is None:
            return
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


ELEMENT = "element-6066-11e4-a52e-4f735466cecf"


def drag_rotatables(driver):
    """Drags the mouse across every canvas.rotatable; returns their ids."""
    ids = driver.execute("return Array.from(document.querySelectorAll('canvas.rotatable'))"
                         ".map(function (e) { return e.id; });")
    for canvas_id in ids:
        driver.execute("document.getElementById('%s').scrollIntoView({block: 'center'});"
                       % canvas_id)
        element = driver.command("POST", "/element",
                                 {"using": "css selector", "value": "#" + canvas_id})
        mouse = [
            {"type": "pointerMove", "duration": 0, "origin": {ELEMENT: element[ELEMENT]},
             "x": 0, "y": 0},
            {"type": "pointerDown", "button": 0},
            {"type": "pointerMove", "duration": 150, "origin": "pointer", "x": 60, "y": 25},
            {"type": "pointerMove", "duration": 150, "origin": "pointer", "x": -20, "y": 30},
            {"type": "pointerUp", "button": 0},
        ]
        driver.command("POST", "/actions", {"actions": [
            {"type": "pointer", "id": "mouse", "parameters": {"pointerType": "mouse"},
             "actions": mouse}]})
    # the redraws wait for an animation frame
    driver.execute_async(WAIT_FRAMES_SCRIPT)
    return ids


def click_all(driver, selectors):
    """Clicks the first element matching each selector; returns the selectors that matched."""
    clicked = []
    for selector in selectors:
        found = driver.command("POST", "/elements", {"using": "css selector", "value": selector})
        if not found:
            continue
        driver.command("POST", "/element/%s/click" % found[0][ELEMENT], {})
        clicked.append(selector)
    # redraws may wait for an animation frame
    driver.execute_async(WAIT_FRAMES_SCRIPT)
    return clicked


def click_picks(driver, canvas_ids):
    """Clicks each canvas at its data-pick-x, data-pick-y (CSS pixels from its top left corner,
    where the page says a click picks something: data-pick-grasp); returns, per canvas that had
    such a point, {"id": ..., "x": ..., "y": ..., "pick": data-pick-grasp before the click}."""
    clicked = []
    for canvas_id in canvas_ids:
        where = driver.execute(
            "var c = document.getElementById('%s');"
            "if (!c || c.dataset.pickX === undefined) return null;"
            "c.scrollIntoView({block: 'center'});"
            "var r = c.getBoundingClientRect();"
            "return {x: Math.round(r.left + c.clientLeft + Number(c.dataset.pickX)),"
            "        y: Math.round(r.top + c.clientTop + Number(c.dataset.pickY)),"
            "        pick: c.dataset.pickGrasp};" % canvas_id)
        if not where:
            continue
        mouse = [
            {"type": "pointerMove", "duration": 0, "origin": "viewport",
             "x": where["x"], "y": where["y"]},
            {"type": "pointerDown", "button": 0},
            {"type": "pointerUp", "button": 0},
        ]
        driver.command("POST", "/actions", {"actions": [
            {"type": "pointer", "id": "mouse", "parameters": {"pointerType": "mouse"},
             "actions": mouse}]})
        driver.command("DELETE", "/actions")
        clicked.append({"id": canvas_id, "x": where["x"], "y": where["y"], "pick": where["pick"]})
    driver.execute_async(WAIT_FRAMES_SCRIPT)
    return clicked


def png_colors(data):
    """(width, height, distinct colours) of an 8-bit RGB or RGBA PNG (zlib, no other module)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, header = 8, [], None
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    width, height = int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big")
    depth, color_type, interlace = header[8], header[9], header[12]
    if depth != 8 or color_type not in (2, 6) or interlace:
        raise ValueError("unsupported PNG (depth %d, colour type %d)" % (depth, color_type))
    bpp = 3 if color_type == 2 else 4
    raw = zlib.decompress(b"".join(idat))
    stride = width * bpp
    previous = bytearray(stride)
    colors = set()
    for y in range(height):
        start = y * (stride + 1)
        kind, row = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = row[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        colors.update(bytes(row[i:i + 3]) for i in range(0, stride, bpp))
        previous = row
    return width, height, len(colors)


def screenshot(driver, page, directory):
    """Saves the page's viewport as DIRECTORY/<page name>.png and, when it has one, its
    #view-3d canvas as <page name>.view-3d.png; returns {"page": {...}, "view-3d": {...}}, each
    {"path", "width", "height", "colors": distinct colours of the decoded pixels}."""
    stem = pathlib.Path(page).stem
    shots = {}
    found = driver.command("POST", "/elements", {"using": "css selector", "value": "#view-3d"})
    targets = [("page", "/screenshot")]
    if found:
        driver.execute("document.getElementById('view-3d').scrollIntoView({block: 'center'});")
        targets.append(("view-3d", "/element/%s/screenshot" % found[0][ELEMENT]))
    for name, path in targets:
        png = base64.b64decode(driver.command("GET", path))
        out = os.path.join(directory, stem + ("" if name == "page" else "." + name) + ".png")
        with open(out, "wb") as f:
            f.write(png)
        width, height, colors = png_colors(png)
        shots[name] = {"path": out, "width": width, "height": height, "colors": colors}
    return shots


def wait_ready(driver, deadline, timeout, console):
    """Waits until the loaded page sets its ready flag or `deadline` (time.monotonic()) passes;
    returns None when ready, else why not. Console entries read meanwhile go to `console`."""
    if driver.execute("return !!document.body && document.body.dataset.ready === '1'"):
        return None
    # a script that threw will not set the flag
    console.extend(driver.console())
    if any(entry["level"] == "SEVERE" for entry in console):
        return "not ready: the page logged an error"
    remaining = deadline - time.monotonic()
    if remaining > 0 and driver.execute_async(WAIT_READY_SCRIPT, int(remaining * 1000)):
        return None
    return "not ready within %g s" % timeout


def resize_window(driver, size):
    """Sets the browser window to size (width, height) and waits for the page's redraws."""
    driver.command("POST", "/window/rect", {"width": size[0], "height": size[1]})
    driver.execute_async(WAIT_FRAMES_SCRIPT)


def check_page(driver, page, timeout, drag=False, clicks=(), picks=(), shots=None, resize=None):
    """Loads one page and reports what it drew; "error" says why a page is not ready, and
    "loaded" (not printed) whether it finished loading."""
    url = pathlib.Path(page).resolve().as_uri()
    start = time.monotonic()
    deadline = start + timeout
    console, clicked, dragged, elements, picked, screenshots = [], [], [], [], [], {}
    loaded = True
    try:
        # returns when the page has loaded (its inline scripts have run), or fails with the
        # session's page-load timeout
        driver.command("POST", "/url", {"url": url})
        error = wait_ready(driver, deadline, timeout, console)
    except DriverError as e:
        loaded = e.code not in ("timeout", "script timeout")
        error = ("not loaded within %g s" % timeout if e.code == "timeout" else
                 "not ready within %g s" % timeout if e.code == "script timeout" else str(e))
    if error is None:
        clicked = click_all(driver, clicks) if clicks else []
        picked = click_picks(driver, picks) if picks else []
        dragged = drag_rotatables(driver) if drag else []
        if resize:
            resize_window(driver, resize)
        screenshots = screenshot(driver, page, shots) if shots else {}
    if loaded:
        console.extend(driver.console())
        elements = driver.execute(COLLECT_SCRIPT)
    return {"page": page, "ready": error is None, "seconds": round(time.monotonic() - start, 2),
            "error": error, "console": console, "dragged": dragged, "clicked": clicked,
            "picked": picked, "screenshots": screenshots,
            "elements": elements, "loaded": loaded}


def start_driver(args):
    """A driver and browser session; a browser that fails to start (its start is what load
    slows most) is tried once more."""
    try:
        return Driver(args.chromedriver, args.chromium, args.timeout)
    except (RuntimeError, urllib.error.URLError, OSError) as e:
        print("browser_check: the browser did not start (%s); trying again" % str(e)[:200],
              file=sys.stderr, flush=True)
        return Driver(args.chromedriver, args.chromium, args.timeout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pages", nargs="+", help="HTML files to open")
    parser.add_argument("--timeout", type=float, default=60.0,
                        help="seconds for each page to load and set its ready flag (default 60)")
    parser.add_argument("--drag", action="store_true",
                        help="drag the mouse across every rotatable canvas before reporting")
    parser.add_argument("--click", action="append", default=[], metavar="SELECTOR",
                        help="click the first element matching this CSS selector (repeatable)")
    parser.add_argument("--click-pick", action="append", default=[], metavar="CANVAS_ID",
                        help="after the --click clicks, click this canvas where its data-pick-x, "
                        "data-pick-y say (repeatable)")
    parser.add_argument("--screenshot", metavar="DIR",
                        help="save PNG screenshots of each page (and its #view-3d) into DIR")
    parser.add_argument("--resize", metavar="W,H",
                        help="after the clicks and drags, resize the window to W x H pixels")
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    parser.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    args = parser.parse_args()
    for tool in (args.chromium, args.chromedriver):
        if not os.access(tool, os.X_OK):
            print("SKIPPED: %s is not installed (packages chromium, chromium-driver)" % tool)
            return 0
    for page in args.pages:
        if not os.path.isfile(page):
            print("browser_check: error: no such page '%s'" % page, file=sys.stderr)
            return 2

    if args.screenshot and not os.path.isdir(args.screenshot):
        print("browser_check: error: no such directory '%s'" % args.screenshot, file=sys.stderr)
        return 2
    resize = None
    if args.resize:
        try:
            resize = [int(v) for v in args.resize.split(",")]
            if len(resize) != 2 or min(resize) < 100:
                raise ValueError
        except ValueError:
            print("browser_check: error: --resize must be W,H (pixels, at least 100)",
                  file=sys.stderr)
            return 2
    if not args.timeout > 0:
        print("browser_check: error: --timeout must be > 0", file=sys.stderr)
        return 2

    try:
        driver = start_driver(args)
    except (RuntimeError, urllib.error.URLError, OSError) as e:
        print("browser_check: error: the browser did not start: %s" % e, file=sys.stderr)
        return 1
    ok = True
    try:
        for page in args.pages:
            result = check_page(driver, page, args.timeout, args.drag, args.click,
                                args.click_pick, args.screenshot, resize)
            bad = [e for e in result["console"] if e["level"] in ("SEVERE", "WARNING")]
            ok = ok and result["ready"] and not bad
            if result["error"]:
                print("browser_check: %s: %s (%.1f s)" % (page, result["error"], result["seconds"]),
                      file=sys.stderr, flush=True)
            if not result.pop("loaded"):
                # the renderer may still be busy with it: the next page gets a new browser
                driver.close()
                driver = start_driver(args)
            print(json.dumps(result), flush=True)
    finally:
        driver.close()
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
