"""The page's files, downloads and toolbar, as a student uses them: checks
run by test_page.py in its one page session (run_file_checks).

  picker      the toolbar's Open… and the panel's Open… open the browser's
              file chooser; a scene set on the file input opens
  drop        a scene dropped on the page opens; a .gltf dropped with its
              buffers and texture opens as the model (the same validating
              loader, which finds them beside it)
  model       the sword as a user's .glb opens; a truncated .glb shows the
              loader's error and the scene stays
  save        Save downloads the scene under the File field's name, and the
              download is the scene the page shows
  screenshot  Screenshot downloads a PNG of the canvas's size
  fullscreen  the button makes the stage fullscreen; F11 leaves it
  scale       A+ and A− scale the text by 1.125 and back
"""
import base64
import json
import os
import struct
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _scene(name):
    with open(os.path.join(ROOT, "assets", "scenes", name), encoding="utf-8") as f:
        return f.read()


def _mouse_click(page, x, y):
    """A real click (the browser counts it as the user's: file choosers and
    fullscreen need one), at page CSS pixels."""
    page.browser.mouse("mouseMoved", x, y)
    page.browser.mouse("mousePressed", x, y, buttons=1)
    page.browser.mouse("mouseReleased", x, y)


def _click(page, element_id):
    x, y, w, h = page.browser.rect(f"document.getElementById({json.dumps(element_id)})")
    _mouse_click(page, x + w / 2, y + h / 2)
    page.settle()


def _click_panel_open(page):
    """The panel's Open… button, just right of its File field."""
    x0, y0, x1, y1 = page.state()["fileField"]
    cx, cy, _, _ = page.canvas()
    _mouse_click(page, cx + x1 + 30, cy + (y0 + y1) / 2)
    page.settle()


def _same_angles(state, scene_text):
    wanted = json.loads(scene_text)["euler"]
    shown = state["scene"]["euler"]
    return shown["seq"] == wanted["seq"] and all(abs(a - b) < 1e-9 for a, b in zip(shown["deg"], wanted["deg"]))


def _chooser_opened(page, action):
    """Whether `action` opened the browser's file chooser (intercepted)."""
    page.browser.call("Page.setInterceptFileChooserDialog", {"enabled": True}, session=True)
    before = len(page.browser.events)
    action()
    page.settle()
    opened = any(e.get("method") == "Page.fileChooserOpened" for e in page.browser.events[before:])
    page.browser.call("Page.setInterceptFileChooserDialog", {"enabled": False}, session=True)
    return opened


def _set_picker_files(page, paths):
    doc = page.browser.call("DOM.getDocument", {}, session=True)
    node = page.browser.call("DOM.querySelector", {"nodeId": doc["root"]["nodeId"], "selector": "#picker"},
                             session=True)
    page.browser.call("DOM.setFileInputFiles", {"files": paths, "nodeId": node["nodeId"]}, session=True)


def _drop(page, files):
    """Drops (name, bytes) files on the page, as a drag from the desktop would."""
    parts = ", ".join(f"new File([Uint8Array.from(atob({json.dumps(base64.b64encode(data).decode())}), "
                      f"c => c.charCodeAt(0))], {json.dumps(name)})" for name, data in files)
    page.js(f"""(() => {{ const dt = new DataTransfer(); for (const f of [{parts}]) dt.items.add(f);
      document.dispatchEvent(new DragEvent('drop', {{dataTransfer: dt, bubbles: true, cancelable: true}}));
      return true; }})()""")
    page.js("new Promise(r => setTimeout(r, 200))")  # the files are read asynchronously
    page.settle()


def _download(page, index):
    return base64.b64decode(page.js(f"gimbal.downloadBase64({index})"))


def run_file_checks(page, results):
    general = _scene("general.json")
    page.open_text("general.json", general)
    page.js("gimbal.dismissMessage()")
    page.settle()

    # picker
    toolbar = _chooser_opened(page, lambda: _click(page, "open"))
    panel = _chooser_opened(page, lambda: _click_panel_open(page))
    with tempfile.TemporaryDirectory() as folder:
        picked = os.path.join(folder, "picked.json")
        with open(picked, "w", encoding="utf-8") as f:
            f.write(_scene("lock_zxz.json"))
        _set_picker_files(page, [picked])
        page.js("new Promise(r => setTimeout(r, 200))")
        page.settle()
    state = page.state()
    results.check("picker", toolbar and panel and state["messageKind"] != "error"
                  and _same_angles(state, _scene("lock_zxz.json")),
                  f"file chooser from the toolbar {toolbar}, from the panel {panel}; picked.json opened: "
                  f"euler {state['scene']['euler']}, message {state['message']!r}")

    # drop: a scene, then a .gltf with its .bin
    _drop(page, [("dropped.json", _scene("yxz_near_lock.json").encode())])
    state = page.state()
    dropped_scene = _same_angles(state, _scene("yxz_near_lock.json"))
    # tests/data/models/external: a .gltf whose buffers and texture are files
    # beside it, with a space and a percent-encoded name among them, dropped
    # together as a student drops a folder's files.
    folder = os.path.join(ROOT, "tests", "data", "models", "external")
    files = []
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), "rb") as f:
            files.append((name, f.read()))
    _drop(page, files)
    state = page.state()
    dropped_model = state["messageKind"] != "error" and state["model"].endswith("/scene.gltf")
    model_detail = f"scene.gltf with {[n for n, _ in files if n != 'scene.gltf']}: model {state['model']!r}, " \
                   f"message {state['message']!r}"
    results.check("drop", dropped_scene and dropped_model,
                  f"dropped.json opened {dropped_scene}; {model_detail}")

    # model: the sword as a user's file, then a truncated one
    with open(os.path.join(ROOT, "assets", "sword.glb"), "rb") as f:
        sword = f.read()
    page.js(f"gimbal.openBytes('my_sword.glb', Uint8Array.from(atob({json.dumps(base64.b64encode(sword).decode())}),"
            " c => c.charCodeAt(0)))")
    page.settle()
    opened = page.state()
    page.js(f"gimbal.openBytes('broken.glb', Uint8Array.from(atob("
            f"{json.dumps(base64.b64encode(sword[:len(sword) // 2]).decode())}), c => c.charCodeAt(0)))")
    page.settle()
    broken = page.state()
    results.check("model", opened["messageKind"] != "error" and opened["model"].endswith("/my_sword.glb")
                  and broken["messageKind"] == "error" and broken["message"].startswith("broken.glb")
                  and broken["scene"] == opened["scene"],
                  f"my_sword.glb: model {opened['model']!r}, {opened['message']!r}; broken.glb: "
                  f"{broken['message'][:90]!r}, scene unchanged {broken['scene'] == opened['scene']}")
    page.js("gimbal.dismissMessage()")
    page.settle()

    # save
    page.open_text("general.json", general)
    before = page.js("gimbal.downloads.length")
    _click(page, "save")
    downloads = page.js("gimbal.downloads.map(d => [d.name, d.size, d.type])")
    saved_ok, detail = False, f"downloads {downloads[before:]}"
    if len(downloads) > before:
        saved = json.loads(_download(page, before))
        saved_ok = downloads[before][0] == "general.json" and saved["euler"] == page.state()["scene"]["euler"]
        detail = f"{downloads[before][0]} ({downloads[before][1]} bytes), euler {saved['euler']}"
    results.check("save", saved_ok, detail)

    # screenshot
    page.js("gimbal.dismissMessage()")
    before = page.js("gimbal.downloads.length")
    _click(page, "screenshot")
    downloads = page.js("gimbal.downloads.map(d => [d.name, d.size, d.type])")
    shot_ok, detail = False, f"downloads {downloads[before:]}"
    if len(downloads) > before:
        png = _download(page, before)
        width, height = struct.unpack(">II", png[16:24]) if png[:8] == b"\x89PNG\r\n\x1a\n" else (0, 0)
        canvas = page.state()["canvas"]
        shot_ok = downloads[before][0].endswith(".png") and [width, height] == canvas
        detail = f"{downloads[before][0]}: PNG {width}x{height}, canvas {canvas[0]}x{canvas[1]}"
    results.check("screenshot", shot_ok, detail)

    # fullscreen
    _click(page, "fullscreen")
    entered = page.js("document.fullscreenElement ? document.fullscreenElement.id : ''")
    page.browser.key("F11", "F11", 122)
    page.js("new Promise(r => setTimeout(r, 300))")
    page.settle()
    left = page.js("document.fullscreenElement ? document.fullscreenElement.id : ''")
    results.check("fullscreen", entered == "stage" and left == "", f"after the button {entered!r}, after F11 {left!r}")

    # scale
    scale0 = page.state()["userScale"]
    _click(page, "larger")
    larger = page.state()["userScale"]
    _click(page, "smaller")
    back = page.state()["userScale"]
    results.check("scale", abs(larger / scale0 - 1.125) < 1e-6 and abs(back - scale0) < 1e-6,
                  f"user scale {scale0} → A+ {larger} → A− {back}")
