#!/usr/bin/env python3
"""Opens `grasp report` pages in headless Chromium (through chromedriver, W3C WebDriver) and
prints one JSON object per page, one per line:

  {"page": PATH, "ready": bool, "console": [{"level": ..., "message": ...}, ...],
   "elements": [{"tag": ..., "id": ..., "class": ..., <data-* attributes>}, ...]}

`ready` is whether the page set document.body.dataset.ready = "1" within the timeout;
`elements` lists every canvas, svg and table with its data-* attributes (what the page script
recorded it drew).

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


def check_page(driver, page, timeout):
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
    console = [{"level": entry.get("level"), "message": entry.get("message")}
               for entry in driver.command("POST", "/se/log", {"type": "browser"}) or []]
    return {"page": page, "ready": ready, "console": console,
            "elements": driver.execute(COLLECT_SCRIPT)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pages", nargs="+", help="HTML files to open")
    parser.add_argument("--timeout", type=float, default=60.0,
                        help="seconds to wait for a page to set its ready flag (default 60)")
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
            result = check_page(driver, page, args.timeout)
            bad = [e for e in result["console"] if e["level"] in ("SEVERE", "WARNING")]
            ok = ok and result["ready"] and not bad
            print(json.dumps(result), flush=True)
    finally:
        driver.close()
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
