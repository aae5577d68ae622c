"""A small Chrome DevTools Protocol client: Debian's chromium, headless, driven over its
DevTools WebSocket (python3-websocket). Enough for page tests: navigate, evaluate, click,
screenshot."""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request

import websocket

CHROMIUM = os.environ.get("GAZED_CHROMIUM", "/usr/bin/chromium")


class CdpError(RuntimeError):
    pass


class Chromium:
    """One headless chromium with one page, closed by close() or a with-block."""

    def __init__(self, width=1600, height=1000, timeout_s=30):
        if not os.access(CHROMIUM, os.X_OK):
            raise CdpError(f"{CHROMIUM} not found: install Debian's chromium (scripts/install-deps.sh does)")
        self.profile = tempfile.mkdtemp(prefix="gazed-chromium-")
        argv = [CHROMIUM, "--headless=new", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
                "--no-default-browser-check",
                "--remote-debugging-port=0", f"--user-data-dir={self.profile}", f"--window-size={width},{height}",
                "about:blank"]
        if os.geteuid() == 0:
            argv.insert(1, "--no-sandbox")  # chromium refuses root without it
        self.log = open(os.path.join(self.profile, "chromium.log"), "w")
        self.process = subprocess.Popen(argv, stdout=self.log, stderr=subprocess.STDOUT)
        self.next_id = 0
        port = self._wait_for_port(timeout_s)
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=timeout_s) as reply:
            pages = [t for t in json.load(reply) if t["type"] == "page"]
        if not pages:
            raise CdpError("chromium opened no page")
        self.socket = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=timeout_s,
                                                  suppress_origin=True)
        self.send("Page.enable")
        self.send("Runtime.enable")
        self.console = []  # console messages and uncaught exceptions of the page

    def _wait_for_port(self, timeout_s):
        path = os.path.join(self.profile, "DevToolsActivePort")
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise CdpError(f"chromium exited with {self.process.returncode}: {self.chromium_log()}")
            if os.path.exists(path):
                lines = open(path).read().split()
                if lines:
                    return int(lines[0])
            time.sleep(0.1)
        raise CdpError(f"chromium gave no DevTools port within {timeout_s} s")

    def chromium_log(self):
        self.log.flush()
        return open(os.path.join(self.profile, "chromium.log")).read()[-2000:]

    def send(self, method, **params):
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("method") in ("Runtime.consoleAPICalled", "Runtime.exceptionThrown"):
                self.console.append(json.dumps(message["params"])[:500])
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise CdpError(f"{method}: {message['error']}")
                return message.get("result", {})

    def navigate(self, url):
        self.send("Page.navigate", url=url)

    def evaluate(self, expression):
        """The value of a JavaScript expression (awaited if it is a promise)."""
        result = self.send("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise CdpError(f"{expression}: {result['exceptionDetails'].get('text')} "
                           f"{result['exceptionDetails'].get('exception', {}).get('description', '')}")
        return result["result"].get("value")

    def wait_for(self, expression, timeout_s, what):
        """Polls until `expression` is truthy; returns its value, or raises naming `what`."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.1)
        raise CdpError(f"not within {timeout_s} s: {what}")

    def open_viewer(self, url):
        """Opens gazeview's page at `url` and waits until it has drawn ten left-eye frames."""
        self.navigate(url)
        self.wait_for("typeof gazeview === 'object' && (gazeview.frames.left_eye || {}).count > 10", 30,
                      "the page draws the left eye")

    def click(self, x, y):
        """A left click at viewport coordinates, as a mouse gives it."""
        for kind in ("mousePressed", "mouseReleased"):
            self.send("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", clickCount=1)

    def screenshot(self, path):
        data = self.send("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as out:
            out.write(base64.b64decode(data))

    def close(self):
        try:
            self.socket.close()
        except Exception:
            pass
        self.process.terminate()
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
