#!/usr/bin/env python3
"""Headless Chromium driven over the DevTools protocol on a pipe.

The page's browser tests (docs/web.md) open the page, move the mouse, press
keys and take screenshots through this one module, with nothing from npm:
Chromium is started with --remote-debugging-pipe, reads commands on its file
descriptor 3 and writes answers and events on 4, each message JSON ended by a
NUL byte. Screenshots are the compositor's (Page.captureScreenshot), which is
what a person sees; gl.readPixels would read the drawing buffer instead.

  python3 browser.py --self-test   a WebGL2 page, its pixels (whole and
                                   clipped), a click and a key read back,
                                   and its console: one line and exit 0
                                   when all hold
"""
import base64
import json
import os
import select
import subprocess
import sys
import tempfile
import time

CHROMIUM = os.environ.get("GIMBAL_CHROMIUM", "/usr/bin/chromium")


class BrowserError(Exception):
    pass


class Browser:
    """One headless Chromium with one page, at width × height CSS pixels."""

    def __init__(self, width=1280, height=720, timeout=30.0, software_gl=True):
        self.timeout = timeout
        self._profile = tempfile.TemporaryDirectory(prefix="gimbal-chromium-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        # SwiftShader: WebGL2 without a GPU, the same on every machine.
        gl = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"] if software_gl else []
        args = [CHROMIUM, "--headless=new", "--no-sandbox", "--remote-debugging-pipe",
                "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                "--disable-background-networking", "--hide-scrollbars", "--mute-audio",
                f"--user-data-dir={self._profile.name}", f"--window-size={width},{height}"] + gl
        # The child's descriptors 3 and 4 are the two pipe ends: copied out
        # of the way first, so that neither end is overwritten by the other,
        # and kept open by pass_fds (Popen closes the others after wire()).
        def wire():
            reading, writing = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(reading, 3)
            os.dup2(writing, 4)
        self._process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                         stderr=subprocess.DEVNULL, pass_fds=(3, 4), preexec_fn=wire)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        self.console = []  # (level, text) of console calls and uncaught exceptions
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self._session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable", session=True)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=True)

    def close(self):
        if self._process.poll() is None:
            try:
                self.call("Browser.close")
            except BrowserError:
                pass
            try:
                self._process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        for fd in (self._to_browser, self._from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        self._profile.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # The protocol: one command out, answers matched by id, events kept.
    def call(self, method, params=None, session=False):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = self._session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + self.timeout
        while True:
            reply = self._read(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error'].get('message', reply['error'])}")
                return reply.get("result", {})
            self._keep(reply)

    def _read(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError(f"no answer from Chromium within {self.timeout:.0f} s")
            ready, _, _ = select.select([self._from_browser], [], [], left)
            if ready:
                chunk = os.read(self._from_browser, 1 << 16)
                if not chunk:
                    raise BrowserError("Chromium closed its pipe (it exited)")
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def _keep(self, event):
        method = event.get("method", "")
        params = event.get("params", {})
        if method == "Runtime.consoleAPICalled":
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", []))
            self.console.append((params.get("type", "log"), text))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            text = details.get("exception", {}).get("description") or details.get("text", "")
            self.console.append(("error", text))
        elif method == "Log.entryAdded":
            entry = params.get("entry", {})
            text = entry.get("text", "")
            if entry.get("url"):
                text += f" ({entry['url']})"  # which resource, for a failed load
            self.console.append((entry.get("level", "info"), text))
        self.events.append(event)

    # What a test does with the page.
    def navigate(self, url):
        self.call("Page.navigate", {"url": url}, session=True)

    def evaluate(self, expression):
        """The value of a JavaScript expression (awaited if it is a promise)."""
        result = self.call("Runtime.evaluate",
                           {"expression": expression, "returnByValue": True, "awaitPromise": True}, session=True)
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression}: {result['exceptionDetails'].get('text', 'threw')}")
        return result.get("result", {}).get("value")

    def wait_for(self, expression, timeout=None):
        """Polls until the expression is truthy; its value, or BrowserError."""
        deadline = time.monotonic() + (timeout or self.timeout)
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.05)
        raise BrowserError(f"still false after {timeout or self.timeout:.0f} s: {expression}")

    def mouse(self, kind, x, y, buttons=0):
        """kind: mousePressed, mouseReleased or mouseMoved, at CSS pixels."""
        params = {"type": kind, "x": x, "y": y, "button": "left" if kind != "mouseMoved" or buttons else "none",
                  "buttons": buttons, "clickCount": 1 if kind != "mouseMoved" else 0}
        self.call("Input.dispatchMouseEvent", params, session=True)

    def drag(self, x0, y0, x1, y1, steps=10, between=None):
        """Press, move in equal steps (as a hand does), release. `between`,
        when given, is called after each event (the press, every step, the
        release): a page that reads the mouse once a frame (ImGui 1.86 does)
        needs a frame between them to see each position."""
        def after():
            if between:
                between()
        self.mouse("mouseMoved", x0, y0)
        after()
        self.mouse("mousePressed", x0, y0, buttons=1)
        after()
        for i in range(1, steps + 1):
            self.mouse("mouseMoved", x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, buttons=1)
            after()
        self.mouse("mouseReleased", x1, y1)
        after()

    def key(self, key, code, key_code, text=None):
        """One key press and release, e.g. key("PageDown", "PageDown", 34)."""
        down = {"type": "keyDown", "key": key, "code": code,
                "windowsVirtualKeyCode": key_code, "nativeVirtualKeyCode": key_code}
        if text is not None:
            down["text"] = text
        self.call("Input.dispatchKeyEvent", down, session=True)
        self.call("Input.dispatchKeyEvent", {"type": "keyUp", "key": key, "code": code,
                                             "windowsVirtualKeyCode": key_code,
                                             "nativeVirtualKeyCode": key_code}, session=True)

    def screenshot(self, clip=None):
        """The page as shown, PNG bytes. clip: (x, y, width, height) in CSS
        pixels, e.g. an element's rect(), shot at scale 1 (whole pixels, at
        deviceScaleFactor 1, are the page's own pixels, unresampled)."""
        params = {"format": "png"}
        if clip is not None:
            x, y, width, height = clip
            params["clip"] = {"x": x, "y": y, "width": width, "height": height, "scale": 1}
        data = self.call("Page.captureScreenshot", params, session=True)["data"]
        return base64.b64decode(data)

    def rect(self, expression):
        """(x, y, width, height) in CSS pixels of the element an expression
        names, e.g. rect("document.getElementById('canvas')")."""
        r = self.evaluate(f"(() => {{ const r = ({expression}).getBoundingClientRect(); "
                          f"return [r.left, r.top, r.width, r.height]; }})()")
        return tuple(r)

    def animation_frames(self, count=1):
        """Returns after `count` of the page's animation frames."""
        self.evaluate(f"new Promise(r => {{ let n = {int(count)}; "
                      f"const f = () => (--n > 0 ? requestAnimationFrame(f) : r(true)); requestAnimationFrame(f); }})")

    def errors(self):
        return [text for level, text in self.console if level in ("error", "assert")]


def png_pixels(png):
    """(width, height, rows) of an 8-bit RGB or RGBA PNG, rows of (r, g, b)
    tuples: enough to read a screenshot back without an imaging library."""
    import struct
    import zlib
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        raise BrowserError("not a PNG")
    at, idat, header = 8, b"", None
    while at < len(png):
        length, kind = struct.unpack(">I4s", png[at:at + 8])
        body = png[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise BrowserError(f"unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def png_bytes(width, height, rows):
    """An 8-bit RGB PNG of rows of (r, g, b) tuples, as png_pixels reads
    them (unfiltered, zlib level 6): for an edited copy of a shot."""
    import struct
    import zlib

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = bytearray()
    for row in rows:
        raw.append(0)
        for pixel in row:
            raw.extend(pixel[:3])
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(bytes(raw), 6)) + chunk(b"IEND", b""))


SELF_TEST_PAGE = """<!doctype html><html><body style="margin:0;background:#000">
<canvas id="c" width="320" height="240" style="display:block"></canvas><script>
window.seen = [];
const gl = document.getElementById('c').getContext('webgl2');
window.webgl2 = !!gl;
function draw(r, g, b) { gl.clearColor(r / 255, g / 255, b / 255, 1); gl.clear(gl.COLOR_BUFFER_BIT); }
if (gl) draw(255, 128, 0);
addEventListener('mousedown', e => { seen.push('down ' + e.clientX + ' ' + e.clientY); draw(0, 128, 255); });
addEventListener('keydown', e => seen.push('key ' + e.key));
requestAnimationFrame(() => requestAnimationFrame(() => { window.ready = true; }));
</script></body></html>"""


def self_test():
    """The page's colour, a click and a key, and no console error."""
    with tempfile.TemporaryDirectory(prefix="gimbal-browser-") as folder:
        page = os.path.join(folder, "index.html")
        with open(page, "w") as out:
            out.write(SELF_TEST_PAGE)
        started = time.monotonic()
        with Browser(320, 240) as browser:
            browser.navigate("file://" + page)
            browser.wait_for("window.ready === true")
            first = time.monotonic() - started
            if not browser.evaluate("window.webgl2"):
                raise BrowserError("no WebGL2 context")
            _, _, rows = png_pixels(browser.screenshot())
            if max(abs(a - b) for a, b in zip(rows[120][160], (255, 128, 0))) > 2:
                raise BrowserError(f"the canvas shows {rows[120][160]}, expected (255, 128, 0)")
            browser.mouse("mousePressed", 100, 50, buttons=1)
            browser.mouse("mouseReleased", 100, 50)
            browser.key("PageDown", "PageDown", 34)
            browser.wait_for("window.seen.length == 2")
            seen = browser.evaluate("window.seen")
            if seen != ["down 100 50", "key PageDown"]:
                raise BrowserError(f"the page saw {seen}")
            browser.animation_frames(2)
            _, _, rows = png_pixels(browser.screenshot())
            if max(abs(a - b) for a, b in zip(rows[120][160], (0, 128, 255))) > 2:
                raise BrowserError(f"after the click the canvas shows {rows[120][160]}, expected (0, 128, 255)")
            # A clipped shot: the canvas's own pixels, at its size.
            x, y, w, h = browser.rect("document.getElementById('c')")
            width, height, rows = png_pixels(browser.screenshot((x + 150, y + 110, 20, 10)))
            if (width, height) != (20, 10) or max(abs(a - b) for a, b in zip(rows[5][10], (0, 128, 255))) > 2:
                raise BrowserError(f"a 20x10 clip of the canvas is {width}x{height}, showing {rows[5][10]}")
            if browser.errors():
                raise BrowserError("console errors: " + "; ".join(browser.errors()))
        print(f"browser.py: WebGL2 page drawn, click and key seen, no console error "
              f"(first frame {first:.2f} s after start)")


if __name__ == "__main__":
    if sys.argv[1:] != ["--self-test"]:
        print(__doc__.strip(), file=sys.stderr)
        sys.exit(2)
    try:
        self_test()
    except BrowserError as error:
        print(f"browser.py: {error}", file=sys.stderr)
        sys.exit(1)
