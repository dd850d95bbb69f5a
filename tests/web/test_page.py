#!/usr/bin/env python3
"""The page's browser test: the built page (scripts/web, build/web/page) in
one headless Chromium (browser.py, SwiftShader), served by one HTTP server
of our own on 127.0.0.1 at a port the system picks, both stopped at the end.

  test_page.py PAGE_DIR GOLDEN_DIR DESKTOP_GOLDEN_DIR GOLDEN_CHECK OUT_DIR [GIMBAL_RENDER] [--update]

  PAGE_DIR            the page: index.html, page.js, gimbal-lab.js, gimbal-lab.wasm
  GOLDEN_DIR          the page's goldens (tests/golden/web/NAME.png)
  DESKTOP_GOLDEN_DIR  gimbal-render's goldens (tests/golden/NAME_ui.png), the cross-check
  GOLDEN_CHECK        the golden_check executable (--rule web, --rule web-desktop)
  OUT_DIR             where the shots (web_NAME.png) and any diffs go
  GIMBAL_RENDER       (optional) the desktop's gimbal-render: a broken scene's
                      message must be the line it prints for the same file
  --update            write the shots into GOLDEN_DIR as the page's goldens
                      instead of comparing with them (never the desktop ones)

Checks, one line each (PASS or FAIL, with its figures); exit 1 if any fails:
  1 load       index.html?size=960x540 draws its first frame, canvas 960x540
  2 golden     every scene (assets/scenes, openText) and tour step
               (tourStep(n)), each on a freshly loaded page, mouse off the
               canvas, against the page's golden (--rule web) and the
               desktop's NAME_ui golden (--rule web-desktop; the panel's
               File row and the tour's step badge, which differ by design,
               painted over in both copies)
  3 slider     dragging α's slider 120 px turns α by > 5° and changes the
               left view's pixels
  4 pagedown   PageDown at tour step 3 shows step 4
  5 link       gimbal.link() of step 5 in a dragged pose reopens both
  6 broken     a broken scene and one with a wrong type: an error banner
               "NAME: …", naming the problem, and the scene unchanged
  7 files      the page's files, downloads and toolbar (file_checks.py)
  8 console    no console error over the whole session
and the median frame time while dragging ("interactive frames: median N ms").
"""
import functools
import http.server
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import threading
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser import Browser, BrowserError, png_bytes, png_pixels  # noqa: E402
from file_checks import run_file_checks  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SIZE = (960, 540)  # the desktop goldens' size (GIMBAL_GOLDEN_SIZE)
WINDOW = (1280, 800)  # room for the toolbar above a 960x540 canvas
CANVAS = "document.getElementById('canvas')"
TOLERANCE = 8  # the golden rule's channel tolerance, for the drag's pixel count


class Server:
    """The page's folder over HTTP on 127.0.0.1, in a thread of this process."""

    def __init__(self, folder):
        handler = functools.partial(Quiet, directory=folder)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.port = self.httpd.server_address[1]
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    def close(self):
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join()


class Quiet(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".wasm": "application/wasm", ".js": "text/javascript"}
    requests = []  # paths asked for, for the report of a 404

    def log_message(self, format, *args):
        pass

    def send_error(self, code, message=None, explain=None):
        Quiet.requests.append((code, self.path))
        super().send_error(code, message, explain)


class Results:
    def __init__(self):
        self.failed = []
        self.count = 0

    def check(self, name, ok, detail):
        self.count += 1
        print(f"{'PASS' if ok else 'FAIL'} {name}: {detail}", flush=True)
        if not ok:
            self.failed.append(name)
        return ok


# Until the page is idle: gimbal.busy() false on two animation frames in a
# row. The page draws while it is busy (an event asks for three frames, the
# last a still one) and then draws nothing, so its last picture is the
# still one of the state it is in.
SETTLE = """(async (timeoutMs) => {
  const start = performance.now();
  const frame = () => new Promise(r => requestAnimationFrame(r));
  let idle = 0;
  while (performance.now() - start < timeoutMs) {
    await frame();
    idle = gimbal.busy() ? 0 : idle + 1;
    if (idle >= 2) return {frames: gimbal.frames, ms: performance.now() - start};
  }
  return {frames: gimbal.frames, ms: performance.now() - start, timeout: true};
})(%d)"""


class Page:
    def __init__(self, browser, base):
        self.browser = browser
        self.base = base

    def js(self, expression):
        return self.browser.evaluate(expression)

    def open(self, url, timeout=60.0):
        """Navigates and waits for the first frame: seconds it took."""
        started = time.monotonic()
        self.browser.navigate("about:blank")  # a fresh document even when only the hash differs
        self.browser.navigate(url)
        self.browser.wait_for("window.gimbal && gimbal.ready === true && gimbal.frames >= 1", timeout)
        return time.monotonic() - started

    def settle(self, timeout_ms=20000):
        result = self.js(SETTLE % timeout_ms)
        if result.get("timeout"):
            raise BrowserError(f"the page stayed busy for {timeout_ms / 1000:.0f} s")
        return result

    def state(self):
        return self.js("gimbal.state()")

    def canvas(self):
        return self.browser.rect(CANVAS)

    def mouse_away(self):
        """The mouse outside the canvas (below it, right of it), then settled."""
        x, y, w, h = self.canvas()
        self.browser.mouse("mouseMoved", min(x + w + 20, WINDOW[0] - 2), min(y + h + 20, WINDOW[1] - 2))
        self.settle()

    def shot(self):
        x, y, w, h = self.canvas()
        return self.browser.screenshot((round(x), round(y), round(w), round(h)))

    def one_frame(self, timeout_ms=2000):
        """Waits for the page to draw one more frame (or timeout_ms)."""
        self.js("""(async () => { const f = gimbal.frames, t = performance.now();
          while (gimbal.frames <= f && performance.now() - t < %d)
            await new Promise(r => requestAnimationFrame(r)); })()""" % timeout_ms)

    def open_text(self, name, text):
        self.js(f"gimbal.openText({json.dumps(name)}, {json.dumps(text)})")
        self.settle()

    def drag_slider(self, index, dx, steps=12):
        """Drags slider `index` (0 = α) from its middle by dx canvas pixels,
        a frame after each mouse event. Returns the start point in canvas px."""
        sliders = self.state()["sliders"]
        x0, y0, x1, y1 = sliders[index]
        cx, cy, _, _ = self.canvas()
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        self.browser.drag(cx + mx, cy + my, cx + mx + dx, cy + my, steps=steps, between=self.one_frame)
        return mx, my


def golden_names():
    """(name, kind, argument): each scene by its stem, each tour step as
    lecture_NN_name, in the order of assets/lecture's files."""
    scenes = sorted(f for f in os.listdir(os.path.join(ROOT, "assets", "scenes")) if f.endswith(".json"))
    steps = sorted(f for f in os.listdir(os.path.join(ROOT, "assets", "lecture")) if f.endswith(".json"))
    return ([(s[:-5], "scene", s) for s in scenes] +
            [("lecture_" + s[:-5], "step", n) for n, s in enumerate(steps, 1)])


FIGURES = re.compile(r"max channel difference (\d+); (\d+) pixels \(([\d.]+)%\) over \d+ .*?tile at "
                     r"\((\d+, \d+)\): (\d+) pixels over .*?worst block mean difference ([\d.]+)")


def compare(golden_check, rule, actual, golden, diff):
    """(passes, figures dict or None, one-line text) of golden_check --rule."""
    run = subprocess.run([golden_check, "--rule", rule, actual, golden, diff], capture_output=True, text=True)
    m = FIGURES.search(run.stdout)
    figures = None
    if m:
        figures = {"max": int(m[1]), "pixels": int(m[2]), "percent": float(m[3]), "tile": int(m[5]),
                   "block": float(m[6])}
        text = (f"{figures['pixels']} px ({figures['percent']:.4f}%) over {TOLERANCE}, tile {figures['tile']}"
                + (f" at ({m[4]})" if figures["tile"] else "") + ", "
                f"block mean {figures['block']:.4f}, max {figures['max']}")
    else:
        text = (run.stderr.strip() or run.stdout.strip()).splitlines()[0] if (run.stderr or run.stdout) else ""
    if run.returncode != 0 and figures:
        text += " (" + "; ".join(f for f in run.stdout.strip().split("; ") if f.startswith("FAILS")) + f"; diff {diff})"
    return run.returncode == 0, figures, text


def differing_pixels(png_a, png_b, region):
    """Pixels of region (x0, y0, x1, y1) where a channel differs by more than TOLERANCE."""
    _, _, a = png_pixels(png_a)
    _, _, b = png_pixels(png_b)
    x0, y0, x1, y1 = region
    count = 0
    for y in range(y0, y1):
        ra, rb = a[y], b[y]
        for x in range(x0, x1):
            if max(abs(p - q) for p, q in zip(ra[x], rb[x])) > TOLERANCE:
                count += 1
    return count


def file_row(state):
    """The panel's File row from its field to the right edge, (x0, y0, x1,
    y1) in whole canvas pixels, or None when the panel shows none. The page
    names the opened file there and its button reads "Open…" (it opens the
    browser's picker), where gimbal-render's panel shows the field's hint
    "scene.json" and "Open": different by design, so the cross-check with the
    desktop goldens leaves that row out of both images."""
    field = state.get("fileField")
    if not field or len(field) != 4 or field[2] <= field[0]:
        return None
    return (int(field[0]) - 2, int(field[1]) - 2, SIZE[0], min(SIZE[1], int(field[3]) + 3))


# The tour's "Step N / 18" badge at the top right of the page's tour steps,
# (x0, y0, x1, y1) at 960x540: gimbal-render draws a lesson's scene file, not
# the tour, so its goldens have no badge. Measured: the badge's pixels span
# x 760..946 ("Step 10 / 18") or 777..946 ("Step 1 / 18"), y 9..46.
STEP_BADGE = (700, 5, 952, 51)


def masked_copy(path, rects, out_path):
    """A copy of the PNG at path with each rectangle painted black."""
    with open(path, "rb") as f:
        width, height, rows = png_pixels(f.read())
    for x0, y0, x1, y1 in rects:
        x0, x1 = max(0, x0), min(width, x1)
        for y in range(max(0, y0), min(height, y1)):
            rows[y][x0:x1] = [(0, 0, 0)] * (x1 - x0)
    with open(out_path, "wb") as f:
        f.write(png_bytes(width, height, rows))
    return out_path


def angle_delta(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def euler(scene):
    e = scene.get("euler", {})
    return e.get("seq"), e.get("deg")


def run_checks(args, page, results, server_base):
    browser = page.browser
    # 1. The first frame.
    first = page.open(server_base + "index.html?size=%dx%d" % SIZE)
    canvas = page.js(f"[{CANVAS}.width, {CANVAS}.height]")
    x, y, w, h = page.canvas()
    load_errors = browser.errors()
    results.check("load", not load_errors and canvas == list(SIZE) and (w, h) == SIZE and x == round(x)
                  and y == round(y),
                  f"first frame {first:.1f} s; canvas {canvas[0]}x{canvas[1]} at ({x:g}, {y:g}), "
                  f"{w:g}x{h:g} CSS px; console errors: {len(load_errors)}"
                  + ("".join("\n    " + e for e in load_errors)))
    tour_steps = page.state()["tourSteps"]

    # 2. The goldens.
    names = golden_names()
    lecture_count = sum(1 for _, kind, _ in names if kind == "step")
    if tour_steps != lecture_count:
        results.check("tour", False, f"state().tourSteps is {tour_steps}, assets/lecture holds {lecture_count}")
    os.makedirs(args.out, exist_ok=True)
    if args.update:
        os.makedirs(args.golden_dir, exist_ok=True)
    worst = {"web": {}, "web-desktop": {}}
    shot_times = []
    for name, kind, what in names:
        started = time.monotonic()
        # A fresh page for each, as each desktop golden is a fresh
        # gimbal-render: the panel's tab and the like carry over otherwise.
        # gimbal.restart() is a new visit without loading the page again
        # (a reload compiles its WebAssembly anew: 1.3 s a shot).
        page.js("gimbal.restart()")
        page.settle()
        if kind == "scene":
            with open(os.path.join(ROOT, "assets", "scenes", what), encoding="utf-8") as f:
                page.open_text(what, f.read())
            st = page.state()
            if st["messageKind"] == "error":
                results.check("golden " + name, False, f"openText gave an error: {st['message']}")
                continue
            page.js("gimbal.dismissMessage()")
        else:
            page.js(f"gimbal.tourStep({what})")
        page.mouse_away()
        st = page.state()
        png = page.shot()
        shot_times.append(time.monotonic() - started)
        actual = os.path.join(args.out, f"web_{name}.png")
        with open(actual, "wb") as out:
            out.write(png)
        if kind == "step" and st["tourStep"] != what:
            results.check("golden " + name, False, f"tourStep({what}) shows step {st['tourStep']}")
            continue
        parts, ok = [], True
        if args.update:
            shutil.copyfile(actual, os.path.join(args.golden_dir, name + ".png"))
            parts.append("web golden written")
        else:
            passed, figures, text = compare(args.golden_check, "web", actual,
                                            os.path.join(args.golden_dir, name + ".png"),
                                            os.path.join(args.out, f"web_{name}.diff.png"))
            ok &= passed
            parts.append("web: " + text)
            if figures:
                worst["web"][name] = figures
        web_shot, desktop_golden = actual, os.path.join(args.desktop_dir, name + "_ui.png")
        masks = [("file row", file_row(st))] + ([("step badge", STEP_BADGE)] if kind == "step" else [])
        masks = [(what, rect) for what, rect in masks if rect]
        if masks and os.path.isfile(desktop_golden):
            rects = [rect for _, rect in masks]
            web_shot = masked_copy(actual, rects, os.path.join(args.out, f"web_{name}.masked.png"))
            desktop_golden = masked_copy(desktop_golden, rects,
                                         os.path.join(args.out, f"desktop_{name}_ui.masked.png"))
        passed, figures, text = compare(args.golden_check, "web-desktop", web_shot, desktop_golden,
                                        os.path.join(args.out, f"web_{name}.desktop-diff.png"))
        if masks:
            text += " (masked: " + ", ".join(f"{what} {rect}" for what, rect in masks) + ")"
        ok &= passed
        parts.append("desktop: " + text)
        if figures:
            worst["web-desktop"][name] = figures
        results.check("golden " + name, ok, "; ".join(parts))
    for rule, figures in worst.items():
        if figures:
            top = lambda key: max(figures.items(), key=lambda item: item[1][key])  # noqa: E731
            print(f"     {rule} maxima over {len(figures)} images: "
                  f"{top('pixels')[1]['pixels']} px ({top('pixels')[1]['percent']:.4f}%, {top('pixels')[0]}), "
                  f"tile {top('tile')[1]['tile']} ({top('tile')[0]}), "
                  f"block mean {top('block')[1]['block']:.4f} ({top('block')[0]}), "
                  f"max channel {top('max')[1]['max']} ({top('max')[0]})")
    if shot_times:
        print(f"     {len(shot_times)} shots, median {statistics.median(shot_times):.2f} s each "
              f"(load, settle, shot)")

    # 3. A drag of α's slider on general.json.
    with open(os.path.join(ROOT, "assets", "scenes", "general.json"), encoding="utf-8") as f:
        general = f.read()
    page.open_text("general.json", general)
    page.js("gimbal.dismissMessage()")
    page.mouse_away()
    before_state, before_png = page.state(), page.shot()
    mx, my = page.drag_slider(0, 120)
    page.mouse_away()
    after_state, after_png = page.state(), page.shot()
    seq0, deg0 = euler(before_state["scene"])
    seq1, deg1 = euler(after_state["scene"])
    turned = angle_delta(deg1[0], deg0[0]) if deg0 and deg1 else 0.0
    sliders_top = int(min(s[1] for s in before_state["sliders"]))
    view = (0, 0, SIZE[0] // 2, min(sliders_top, SIZE[1]))
    changed = differing_pixels(before_png, after_png, view)
    with open(os.path.join(args.out, "web_drag_before.png"), "wb") as out:
        out.write(before_png)
    with open(os.path.join(args.out, "web_drag_after.png"), "wb") as out:
        out.write(after_png)
    results.check("slider", turned > 5.0 and changed > 0 and seq0 == seq1,
                  f"α slider {before_state['sliders'][0]} dragged from ({mx:g}, {my:g}) by 120 px in 12 steps: "
                  f"α {deg0[0] if deg0 else None}° -> {deg1[0] if deg1 else None}° ({turned:.1f}°), "
                  f"β, γ {deg0[1:] if deg0 else None} -> {deg1[1:] if deg1 else None}; "
                  f"{changed} pixels of the left half above the sliders ({view[2]}x{view[3]}) differ")

    # Frame times while dragging: 3 s of a hand moving α's slider to and fro.
    frames = interactive_frames(page)

    # 4. PageDown.
    page.js("gimbal.tourStep(3)")
    page.settle()
    at3 = page.state()["tourStep"]
    browser.key("PageDown", "PageDown", 34)
    page.settle()
    at4 = page.state()["tourStep"]
    results.check("pagedown", at3 == 3 and at4 == 4, f"tourStep(3) shows step {at3}; after PageDown step {at4}")

    # 6. Broken scenes (before 5, which navigates away).
    broken_checks(page, results, general, args.desktop_render)

    # 5. The link of a dragged pose in tour step 5.
    page.js("gimbal.tourStep(5)")
    page.settle()
    page.js("gimbal.dismissMessage()")
    page.drag_slider(0, 60)
    page.mouse_away()
    here = page.state()
    link = page.js("gimbal.link()")
    url = urllib.parse.urljoin(page.js("location.href"), link)
    seconds = page.open(url)
    page.settle()
    there = page.state()
    e_here, e_there = euler(here["scene"]), euler(there["scene"])
    same_angles = (e_here[0] == e_there[0] and e_here[1] and e_there[1] and
                   all(abs(a - b) < 1e-6 for a, b in zip(e_here[1], e_there[1])))
    results.check("link", here["tourStep"] == 5 and there["tourStep"] == 5 and bool(same_angles),
                  f"step {here['tourStep']} {e_here[0]} {e_here[1]} -> link of {len(link)} characters "
                  f"({link[:60]}{'…' if len(link) > 60 else ''}) opened in {seconds:.1f} s: "
                  f"step {there['tourStep']} {e_there[0]} {e_there[1]}; "
                  f"whole scene {'the same' if here['scene'] == there['scene'] else 'differs'}")
    return frames


def interactive_frames(page, seconds=3.0):
    """The page's frame times while α's slider is dragged without pause:
    each frame of the page timed by an animation-frame loop in the page."""
    browser = page.browser
    x0, y0, x1, y1 = page.state()["sliders"][0]
    cx, cy, _, _ = page.canvas()
    mx, my = cx + (x0 + x1) / 2, cy + (y0 + y1) / 2
    page.js("""(() => { window.__frameTimes = []; window.__timing = true;
      let last = gimbal.frames, at = performance.now();
      const tick = t => { if (gimbal.frames !== last) { __frameTimes.push((t - at) / (gimbal.frames - last));
        last = gimbal.frames; at = t; } if (__timing) requestAnimationFrame(tick); };
      requestAnimationFrame(tick); })()""")
    frames0 = page.js("gimbal.frames")
    browser.mouse("mouseMoved", mx, my)
    browser.mouse("mousePressed", mx, my, buttons=1)
    started = time.monotonic()
    i = 0
    while time.monotonic() - started < seconds:
        i += 1
        browser.mouse("mouseMoved", mx + 60 * ((i % 40) / 20 if i % 40 < 20 else (40 - i % 40) / 20), my, buttons=1)
        time.sleep(0.002)
    browser.mouse("mouseReleased", mx, my)
    wall = time.monotonic() - started
    times = page.js("(() => { window.__timing = false; return __frameTimes; })()")
    frames = page.js("gimbal.frames") - frames0
    page.mouse_away()
    if len(times) < 3:
        return None, f"interactive frames: only {len(times)} frames in {wall:.1f} s of dragging"
    median = statistics.median(times[1:])
    return median, (f"interactive frames: median {median:.0f} ms ({len(times)} frames timed over {wall:.1f} s "
                    f"of dragging, {i} mouse moves; gimbal.frames {frames} = {wall * 1000 / max(frames, 1):.0f} ms "
                    f"each; slowest {max(times[1:]):.0f} ms)")


def desktop_message(render, name, text):
    """The one-line error the desktop's reader gives for the file `name`
    holding `text`: gimbal-render run on it in a folder of its own, its
    stderr line without the program's name."""
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
            f.write(text)
        done = subprocess.run([render, name, "-o", "out.png"], cwd=folder, capture_output=True, text=True,
                              timeout=60)
    line = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ""
    return done.returncode, line.removeprefix("gimbal-render: ")


def broken_checks(page, results, general, render=None):
    page.open_text("general.json", general)
    page.js("gimbal.dismissMessage()")
    page.settle()
    good = page.state()["scene"]
    wrong = json.loads(general)
    wrong["euler"]["deg"] = "thirty"
    cases = [("broken.json", '{"euler": ', "invalid JSON"),
             ("wrongtype.json", json.dumps(wrong), "euler.deg")]
    for name, text, problem in cases:
        page.js("gimbal.dismissMessage()")
        page.open_text(name, text)
        st = page.state()
        message = st["message"]
        same, desktop = True, ""
        if render:
            status, line = desktop_message(render, name, text)
            same = status != 0 and line == message
            desktop = f"; the desktop's reader (gimbal-render, exit {status}): " + (
                "the same line" if same else repr(line))
        results.check("broken " + name,
                      st["messageKind"] == "error" and message.startswith(name + ":") and problem in message
                      and st["scene"] == good and same,
                      f"messageKind {st['messageKind']!r}, message {message!r} (expected \"{name}: …{problem}…\"); "
                      f"scene {'unchanged' if st['scene'] == good else 'CHANGED'}{desktop}")
    page.js("gimbal.dismissMessage()")
    page.settle()


def main():
    argv = sys.argv[1:]
    update = "--update" in argv
    argv = [a for a in argv if a != "--update"]
    if len(argv) not in (5, 6) or any(a.startswith("-") for a in argv):
        print(__doc__.strip(), file=sys.stderr)
        return 2

    class Args:
        pass
    args = Args()
    args.page, args.golden_dir, args.desktop_dir, args.golden_check, args.out = argv[:5]
    args.desktop_render = argv[5] if len(argv) == 6 else None
    args.update = update
    for path, what in ((args.page, "page folder"), (args.desktop_dir, "desktop golden folder")):
        if not os.path.isdir(path):
            print(f"test_page.py: no {what} {path}", file=sys.stderr)
            return 2
    for f in ("index.html", "page.js", "gimbal-lab.js", "gimbal-lab.wasm"):
        if not os.path.isfile(os.path.join(args.page, f)):
            print(f"test_page.py: {args.page} lacks {f} (build it with scripts/web)", file=sys.stderr)
            return 2
    if not os.access(args.golden_check, os.X_OK):
        print(f"test_page.py: golden_check {args.golden_check} is not an executable", file=sys.stderr)
        return 2
    if update and os.path.realpath(args.golden_dir) == os.path.realpath(args.desktop_dir):
        print("test_page.py: --update writes the page's goldens, never into the desktop golden folder",
              file=sys.stderr)
        return 2

    results = Results()
    server = Server(args.page)
    browser = None
    frame_ms, frame_line = None, "interactive frames: not measured (the session stopped first)"
    try:
        started = time.monotonic()
        browser = Browser(*WINDOW, timeout=60.0)
        page = Page(browser, f"http://127.0.0.1:{server.port}/")
        try:
            frame_ms, frame_line = run_checks(args, page, results, page.base)
            if not args.update:
                page.open(page.base + f"index.html?size={SIZE[0]}x{SIZE[1]}")
                page.settle()
                run_file_checks(page, results)
        except BrowserError as error:
            results.check("session", False, f"stopped: {error}")
        errors = browser.errors()
        results.check("console", not errors, f"{len(errors)} console errors over the session"
                      + "".join("\n    " + e for e in errors[:20]))
        missing = [p for code, p in Quiet.requests if code == 404]
        if missing:
            print(f"     404s: {', '.join(sorted(set(missing)))}")
        print(frame_line)
        print(f"{results.count - len(results.failed)} of {results.count} checks pass in "
              f"{time.monotonic() - started:.0f} s"
              + (f"; interactive frames median {frame_ms:.0f} ms" if frame_ms is not None else "")
              + (f"; FAILED: {', '.join(results.failed)}" if results.failed else ""))
    finally:
        if browser is not None:
            browser.close()
        server.close()
    return 1 if results.failed else 0


if __name__ == "__main__":
    sys.exit(main())
