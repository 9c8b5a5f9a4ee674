#!/usr/bin/env python3
"""Opens `grasp report` pages in headless Chromium (through chromedriver, W3C WebDriver) and
prints one JSON object per page, one per line:

  {"page": PATH, "ready": bool, "console": [{"level": ..., "message": ...}, ...],
   "elements": [{"tag": ..., "id": ..., "class": ..., <data-* attributes>}, ...]}

`ready` is whether the page set document.body.dataset.ready = "1" within the timeout;
`elements` lists every canvas, svg and table with its data-* attributes (what the page script
recorded it drew). With --drag, every canvas of class "rotatable" is first dragged with the
mouse (W3C actions), and "dragged" lists their ids. With --click SELECTOR (repeatable), the
first element matching each CSS selector is clicked (W3C element click) before the report, in
order; "clicked" lists the selectors that matched.

Exit code 0 when every page got ready without SEVERE or WARNING console entries, 1 otherwise,
2 for bad usage; when Chromium or chromedriver is missing it prints "SKIPPED: ..." and exits 0.
Python 3 standard library only.
"""

import argparse
import json
import os
import pathlib
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

CHROME_ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"]

COLLECT_SCRIPT = """
return Array.from(document.querySelectorAll('canvas, svg, table')).map(function (e) {
  var out = {tag: e.tagName.toLowerCase(), id: e.id || null, 'class': e.getAttribute('class')};
  for (var key in e.dataset) out[key] = e.dataset[key];
  return out;
});
"""


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Driver:
    """A chromedriver process and one browser session."""

    def __init__(self, chromedriver, chromium, timeout):
        self.port = free_port()
        self.process = subprocess.Popen([chromedriver, "--port=%d" % self.port],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.base = "http://127.0.0.1:%d" % self.port
        self.session = None
        # wait for the driver to listen
        deadline = time.monotonic() + timeout
        while True:
            try:
                if self.request("GET", "/status").get("ready"):
                    break
            except (urllib.error.URLError, ConnectionError, OSError):
                pass
            if time.monotonic() > deadline or self.process.poll() is not None:
                self.close()
                raise RuntimeError("chromedriver did not start")
            time.sleep(0.1)
        capabilities = {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium, "args": CHROME_ARGS},
            "goog:loggingPrefs": {"browser": "ALL"},
        }
        value = self.request("POST", "/session", {"capabilities": {"alwaysMatch": capabilities}})
        self.session = value["sessionId"]

    def request(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(request, timeout=120) as response:
                return json.loads(response.read().decode()).get("value")
        except urllib.error.HTTPError as e:
            detail = e.read().decode(errors="replace")
            raise RuntimeError("%s %s: HTTP %d: %s" % (method, path, e.code, detail[:500]))

    def command(self, method, path, body=None):
        return self.request(method, "/session/%s%s" % (self.session, path), body)

    def execute(self, script):
        return self.command("POST", "/execute/sync", {"script": script, "args": []})

    def close(self):
        try:
            if self.session:
                self.command("DELETE", "")
        except (RuntimeError, urllib.error.URLError, OSError):
            pass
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
    time.sleep(0.5)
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
    time.sleep(0.3)
    return clicked


def check_page(driver, page, timeout, drag=False, clicks=()):
    """Loads one page and reports what it drew."""
    url = pathlib.Path(page).resolve().as_uri()
    driver.command("POST", "/url", {"url": url})
    ready = False
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if driver.execute("return document.body ? document.body.dataset.ready || null : null") == "1":
            ready = True
            break
        time.sleep(0.1)
    clicked = click_all(driver, clicks) if clicks and ready else []
    dragged = drag_rotatables(driver) if drag and ready else []
    console = [{"level": entry.get("level"), "message": entry.get("message")}
               for entry in driver.command("POST", "/se/log", {"type": "browser"}) or []]
    return {"page": page, "ready": ready, "console": console, "dragged": dragged,
            "clicked": clicked,
            "elements": driver.execute(COLLECT_SCRIPT)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pages", nargs="+", help="HTML files to open")
    parser.add_argument("--timeout", type=float, default=60.0,
                        help="seconds to wait for a page to set its ready flag (default 60)")
    parser.add_argument("--drag", action="store_true",
                        help="drag the mouse across every rotatable canvas before reporting")
    parser.add_argument("--click", action="append", default=[], metavar="SELECTOR",
                        help="click the first element matching this CSS selector (repeatable)")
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

    driver = Driver(args.chromedriver, args.chromium, timeout=30)
    ok = True
    try:
        for page in args.pages:
            result = check_page(driver, page, args.timeout, args.drag, args.click)
            bad = [e for e in result["console"] if e["level"] in ("SEVERE", "WARNING")]
            ok = ok and result["ready"] and not bad
            print(json.dumps(result), flush=True)
    finally:
        driver.close()
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
