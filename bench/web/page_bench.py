#!/usr/bin/env python3
"""bench/web/page_bench.py [PAGE_DIR] [--runs N] — the web page's figures
(docs/performance.md, "The web page"): its size gzipped, the first frame
after navigation, and interactive frames at 1280x720 in headless Chromium
under SwiftShader. Prints figures; asserts nothing (tests never time).

PAGE_DIR defaults to build/web/page (scripts/web builds it). Each run is a
fresh browser, started before the clock; the page is served from 127.0.0.1.

  first frame: navigation until the page has drawn its first picture
               (gimbal.frames >= 1), median and worst of N runs
  interactive: a camera drag held for 4 s (a pointer move every 10 ms), at
               ?size=1280x720 on the plain start and on tour step 5:
               pictures drawn per second, the median interval between the
               browser's animation frames, and the median time the page
               spent drawing one picture (state().drawMs: the panel, the
               frame's description and the GL calls, in WebAssembly)
  idle:        animation frames in 2 s with nothing to draw, and how many
               pictures were drawn then (0: an idle page draws nothing)
"""
import argparse
import functools
import gzip
import http.server
import os
import statistics
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests", "web"))
from browser import Browser  # noqa: E402


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".wasm": "application/wasm"}

    def log_message(self, *args):
        pass


def serve(folder):
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(QuietHandler, directory=folder))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def page_size(folder):
    rows, raw_total, gz_total = [], 0, 0
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), "rb") as f:
            data = f.read()
        gz = len(gzip.compress(data, 9))
        rows.append((name, len(data), gz))
        raw_total += len(data)
        gz_total += gz
    return rows, raw_total, gz_total


def open_page(browser, url):
    start = time.monotonic()
    browser.navigate(url)
    browser.wait_for("window.gimbal && gimbal.ready && gimbal.frames >= 1", timeout=60)
    first = time.monotonic() - start
    browser.wait_for("!gimbal.busy()", timeout=60)
    return first


def interactive(browser, base, query, seconds=4.0):
    open_page(browser, base + query)
    browser.evaluate("window.__t = []; (function tick(t) { window.__t.push(t); requestAnimationFrame(tick); })"
                     "(performance.now()); 0")
    frames0 = browser.evaluate("gimbal.frames")
    x, y = 320, 180  # on the left view, below the toolbar
    browser.mouse("mouseMoved", x, y)
    browser.mouse("mousePressed", x, y, buttons=1)
    draws, n = [], 0
    start = time.monotonic()
    while time.monotonic() - start < seconds:
        n += 1
        browser.mouse("mouseMoved", x + (n % 60) * 3, y + (n % 9), buttons=1)
        if n % 5 == 0:
            draws.append(browser.evaluate("gimbal.state().drawMs"))
        time.sleep(0.01)
    browser.mouse("mouseReleased", x, y)
    elapsed = time.monotonic() - start
    frames = browser.evaluate("gimbal.frames") - frames0
    ticks = browser.evaluate("window.__t")
    deltas = [b - a for a, b in zip(ticks, ticks[1:])]
    return frames / elapsed, statistics.median(deltas), statistics.median(draws)


def idle(browser, base):
    open_page(browser, base + "?size=1280x720")
    time.sleep(0.5)
    frames0 = browser.evaluate("gimbal.frames")
    ticks = browser.evaluate("new Promise(done => { let n = 0; const t0 = performance.now();"
                             " (function tick(t) { n++; if (t - t0 < 2000) requestAnimationFrame(tick);"
                             " else done(n); })(t0); })")
    return ticks, browser.evaluate("gimbal.frames") - frames0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("page", nargs="?", default=os.path.join(ROOT, "build", "web", "page"))
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    if not os.path.isfile(os.path.join(args.page, "index.html")):
        print(f"page_bench: {args.page}: no index.html (build it with scripts/web)", file=sys.stderr)
        return 1

    rows, raw, gz = page_size(args.page)
    for name, size, packed in rows:
        print(f"size  {name:18} {size / 1e6:7.3f} MB  gzipped {packed / 1e6:6.3f} MB")
    print(f"size  {'whole page':18} {raw / 1e6:7.3f} MB  gzipped {gz / 1e6:6.3f} MB")

    server = serve(args.page)
    base = f"http://127.0.0.1:{server.server_address[1]}/index.html"
    try:
        firsts = []
        for _ in range(args.runs):
            with Browser(width=1280, height=760) as browser:
                firsts.append(open_page(browser, base + "?size=1280x720"))
        print(f"first frame  median {statistics.median(firsts):.2f} s, worst {max(firsts):.2f} s"
              f" ({args.runs} fresh browsers)")
        with Browser(width=1280, height=760) as browser:
            for label, query in (("plain start", "?size=1280x720"), ("tour step 5", "?size=1280x720&tour=5")):
                fps, tick, draw = interactive(browser, base, query)
                print(f"interactive  {label}: {fps:.1f} pictures/s, animation frames every {tick:.1f} ms"
                      f" (median), {draw:.1f} ms to draw one (median)")
            ticks, drawn = idle(browser, base)
            print(f"idle         {ticks} animation frames in 2 s, {drawn} pictures drawn")
            print(f"renderer     {browser.evaluate('gimbal.renderer()')}, anti-aliasing "
                  f"{browser.evaluate('gimbal.state().antiAliasing')}")
    finally:
        server.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
