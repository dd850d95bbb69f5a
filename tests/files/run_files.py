#!/usr/bin/env python3
"""run_files.py — what the three programs promise about files, tried the way
a hostile user would (docs/robustness.md, "What we promise about files").

  run_files.py --render R --lab L --convert C --xvfb-run X --scenes DIR
               --model GLB [--sanitized] CASE

Each CASE runs the real binaries in a fresh folder and compares that folder
before and after, entry by entry (type, mode, size, content, link target):
a refused output leaves it exactly as it was, a finished one adds only the
output. Exit 0 on success, 1 on failure, 77 when the case cannot run here
(ctest reports it skipped): the device case needs root, the window cases
xvfb-run, the memory case a build without AddressSanitizer.
"""
import argparse
import os
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from folder_snapshot import snapshot  # noqa: E402

SKIP = 77
A = None  # the parsed arguments
FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
    return condition


def lab_env(cmd, env):
    """gimbal-lab under AddressSanitizer runs without LeakSanitizer, as in
    scripts/test: Mesa's GLX driver leaks where it cannot be suppressed."""
    if not A.sanitized or A.lab not in cmd:
        return env
    env = dict(env or os.environ)
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":detect_leaks=0"
    return env


# xvfb-run's own clean-up after its command sometimes loses a race with the
# X server it stops: it then prints this line and exits 5 whatever its
# command did (seen in fresh-clone runs, under the sanitizers' load). That
# says nothing of gimbal-lab, so lab() records the lab's own exit status
# (LAB_STATUS below) and run() reports that, without xvfb-run's line.
XVFB_CLEANUP_RACE = b"xvfb-run: error: problem while cleaning up temporary directory\n"
LAB_STATUS = "GIMBAL_TEST_LAB_STATUS"


def run(cmd, cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, timeout=30, preexec=None, env=None):
    env = dict(lab_env(cmd, env) or os.environ)
    status_fd, status_path = tempfile.mkstemp(prefix="lab-status-")  # outside the folder under test
    os.close(status_fd)
    env[LAB_STATUS] = status_path
    try:
        p = subprocess.run(cmd, cwd=cwd, stdin=stdin, stdout=stdout, stderr=subprocess.PIPE, timeout=timeout,
                           preexec_fn=preexec, env=env)
        with open(status_path) as f:
            recorded = f.read().strip()
    except subprocess.TimeoutExpired:
        check(False, "still running after %d s (a hang): %s" % (timeout, " ".join(cmd)))
        return None, b"", b""
    finally:
        os.remove(status_path)
    err = p.stderr
    if cmd[:1] == [A.xvfb_run] and recorded and p.returncode == 5 and err.endswith(XVFB_CLEANUP_RACE):
        return int(recorded), p.stdout or b"", err[:-len(XVFB_CLEANUP_RACE)]
    return p.returncode, p.stdout or b"", err


def lab(args):
    """gimbal-lab under its own X server; the shell between them writes the
    lab's exit status where LAB_STATUS says (run() reads it)."""
    return [A.xvfb_run, "-a", "-s", "-screen 0 1280x800x24", "sh", "-c",
            '"$0" "$@"; s=$?; [ -z "$%s" ] || echo $s > "$%s"; exit $s' % (LAB_STATUS, LAB_STATUS), A.lab] + args


def expect(cmd, cwd, status, line, **kw):
    """Runs cmd: exit `status`, and stderr exactly the one line `line`."""
    code, out, err = run(cmd, cwd, **kw)
    text = err.decode("utf-8", "replace")
    check(code == status, "%s: exit %s, expected %d; stderr: %s" % (" ".join(cmd)[:300], code, status, text[:500]))
    check(text == line + "\n", "%s: stderr is\n    %r\n  expected\n    %r" % (" ".join(cmd)[:300], text[:600], line))
    return code, out, err


def unchanged(folder, before, what):
    after = snapshot(folder)
    check(after == before, "%s changed the folder:\n  before %s\n  after  %s" % (what, sorted(before.items()),
                                                                               sorted(after.items())))


def is_png(path):
    with open(path, "rb") as f:
        data = f.read()
    return data[:8] == b"\x89PNG\r\n\x1a\n" and data[-12:-4] == b"\0\0\0\0IEND"


def scene(name):
    return os.path.join(A.scenes, name)


LOCK = "lock_xyz.json"
PATH_SCENE = "path_euler_vs_slerp.json"
RENDER = "gimbal-render: "
SMALL = ["--size", "64x36"]


# ------------------------------------------------------------------- cases

def case_output_device(w):
    """An output that is a device node is refused, never replaced (as root, rename would)."""
    if os.geteuid() != 0:
        return SKIP
    os.mknod(os.path.join(w, "null"), 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    before = snapshot(w)
    expect([A.render, scene(LOCK), "-o", "null"] + SMALL, w, 1,
           RENDER + "null: cannot write: is a character device, not a regular file; it is not replaced")
    unchanged(w, before, "-o DEVICE")


def case_output_not_regular(w):
    """FIFOs, sockets, folders and symbolic links named as outputs are refused at once."""
    os.mkfifo(os.path.join(w, "fifo.png"))
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(os.path.join(w, "socket.png"))
    os.mkdir(os.path.join(w, "folder.png"))
    with open(os.path.join(w, "victim.png"), "wb") as f:
        f.write(b"the user's file")
    os.symlink("victim.png", os.path.join(w, "link.png"))
    os.symlink("/proc/self/fd/1", os.path.join(w, "stdout"))
    before = snapshot(w)
    for out, problem in (("fifo.png", "is a FIFO (named pipe), not a regular file; it is not replaced"),
                         ("socket.png", "is a socket, not a regular file; it is not replaced"),
                         ("folder.png", "is a folder, not a file; it is not replaced"),
                         ("link.png", "is a symbolic link, which is not followed; name the file itself"),
                         ("stdout", "is a symbolic link, which is not followed; name the file itself"),
                         ("-", "standard output is not supported as an output here; name a file")):
        expect([A.render, scene(LOCK), "-o", out] + SMALL, w, 1, RENDER + out + ": cannot write: " + problem)
    unchanged(w, before, "outputs that are not regular files")


def case_frames_checked_first(w):
    """A frame sequence whose third name is a FIFO writes no frame at all."""
    os.mkfifo(os.path.join(w, "f_2.png"))
    before = snapshot(w)
    expect([A.render, scene(PATH_SCENE), "--frames", "4", "-o", "f_%d.png"] + SMALL, w, 1,
           RENDER + "f_2.png: cannot write: is a FIFO (named pipe), not a regular file; it is not replaced")
    unchanged(w, before, "--frames over a FIFO")


def plant(w, names):
    victim = os.path.join(w, "victim.txt")
    with open(victim, "wb") as f:
        f.write(b"must not change")
    with open("/proc/sys/kernel/ns_last_pid") as f:
        last = int(f.read())
    for pid in range(last + 1, last + 3000):
        for pattern in names:
            os.symlink("victim.txt", os.path.join(w, pattern % pid))


def case_planted_temporaries(w):
    """Symbolic links planted under every temporary name the old code would have used are never followed."""
    plant(w, ("out.png.tmp-%d", ".out.png.%d.tmp", ".out.png.%d-0.tmp", ".shot.png.%d.tmp", ".dump.json.%d.tmp"))
    before = snapshot(w)
    code, _, err = run([A.render, scene(LOCK), "-o", "out.png"] + SMALL, w)
    check(code == 0, "render failed: %s" % err)
    added = {"out.png"}
    if os.path.exists(A.xvfb_run or ""):
        script = os.path.join(w, "moves.txt")
        with open(script, "w") as f:
            f.write("set alpha 5\n")
        before["moves.txt"] = snapshot(w)["moves.txt"]
        code, _, err = run(lab([scene(LOCK), "--window-size", "640x400", "--script", "moves.txt", "--frames", "2",
                                "--screenshot", "shot.png", "--dump-orientations", "dump.json"]), w, timeout=60)
        check(code == 0, "gimbal-lab failed: %s" % err)
        added |= {"shot.png", "dump.json"}
    after = snapshot(w)
    for name in added:
        check(after.get(name, ("missing",))[0] == "file", "%s is %s, not a regular file" % (name, after.get(name)))
        after.pop(name, None)
    check(after == before, "planted links or their target changed: %s" %
          sorted(set(after.items()) ^ set(before.items()))[:6])
    check(is_png(os.path.join(w, "out.png")), "out.png is not a whole PNG")


def case_output_is_input(w):
    """No output may be one of the inputs: the scene, the model, the same file under another name."""
    with open(scene(LOCK), "rb") as f:
        text = f.read()
    with open(os.path.join(w, "x.json"), "wb") as f:
        f.write(text)
    with open(A.model, "rb") as f, open(os.path.join(w, "m.glb"), "wb") as g:
        g.write(f.read())
    os.link(os.path.join(w, "x.json"), os.path.join(w, "hard.png"))
    with open(scene(PATH_SCENE), "rb") as f, open(os.path.join(w, "f_1.png"), "wb") as g:
        g.write(f.read())
    before = snapshot(w)
    same = ": cannot write: is the same file as the input %s; it is not replaced"
    expect([A.render, "x.json", "-o", "x.json"] + SMALL, w, 1, RENDER + "x.json" + same % "x.json")
    expect([A.render, "x.json", "-o", "hard.png"] + SMALL, w, 1, RENDER + "hard.png" + same % "x.json")
    expect([A.render, "x.json", "--model", "m.glb", "-o", "m.glb"] + SMALL, w, 1, RENDER + "m.glb" + same % "m.glb")
    expect([A.render, "f_1.png", "--frames", "3", "-o", "f_%d.png"] + SMALL, w, 1,
           RENDER + "f_1.png" + same % "f_1.png")
    if os.path.exists(A.xvfb_run or ""):
        expect(lab(["x.json", "--window-size", "640x400", "--screenshot", "x.json"]), w, 1,
               "gimbal-lab: x.json: cannot write: is the same file as the input x.json; it is not replaced",
               timeout=60)
    unchanged(w, before, "outputs naming inputs")


def case_frame_patterns(w):
    """Wide %d patterns are written in full or refused; never cut to one name."""
    code, _, err = run([A.render, scene(PATH_SCENE), "--frames", "3", "-o", "f_%099d.png"] + SMALL, w)
    check(code == 0, "%%099d failed: %s" % err)
    names = sorted(os.listdir(w))
    check(names == ["f_%099d.png" % i for i in range(3)], "%%099d made %s" % names)
    for n in names:
        os.remove(os.path.join(w, n))
    expect([A.render, scene(PATH_SCENE), "--frames", "3", "-o", "f_%999d.png"] + SMALL, w, 2,
           RENDER + "-o: the pattern gives frame 0 a name of 1005 bytes; a file name may have at most 255 "
           "(see gimbal-render --help)")
    check(os.listdir(w) == [], "a refused pattern left %s" % os.listdir(w))


def case_memory_limit(w):
    """Under ulimit -v 1 GiB, or a heap limit, an 8192x8192 render says what it needs instead of crashing."""
    if A.sanitized:
        # AddressSanitizer's shadow memory needs terabytes of address space
        # (no ulimit -v or -d), and its operator new reports running out
        # itself instead of calling the new handler.
        return SKIP
    gib = 1 << 30

    def limit():
        import resource
        resource.setrlimit(resource.RLIMIT_AS, (gib, gib))
    expect([A.render, scene(LOCK), "-o", "big.png", "--size", "8192x8192"], w, 1,
           RENDER + "--size 8192x8192: needs about 1984 MiB of memory, and the limit (ulimit -v) is 1024 MiB",
           preexec=limit)
    check(os.listdir(w) == [], "left %s" % os.listdir(w))

    # The heap limit (ulimit -d) is not known in advance: allocations fail
    # midway (operator new, ImGui's font atlas, GL buffers), and each ends in
    # the same one line, with no crash while Mesa is torn down.
    for mib in (300, 600, 900):
        def heap(mib=mib):
            import resource
            resource.setrlimit(resource.RLIMIT_DATA, (mib << 20, mib << 20))
        expect([A.render, scene(LOCK), "-o", "big.png", "--size", "8192x8192"], w, 1,
               RENDER + "out of memory: a 8192x8192 render needs about 1984 MiB; choose a smaller --size or allow "
               "more memory", preexec=heap)
        check(os.listdir(w) == [], "ulimit -d %d MiB left %s" % (mib, os.listdir(w)))


def wait_for(predicate, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.02)
    return False


def case_signals_frames(w):
    """SIGINT, SIGTERM or SIGHUP during --frames: exit 128+signal, finished frames whole, no temporary."""
    for n, sig in enumerate([signal.SIGINT, signal.SIGTERM, signal.SIGHUP] * 3):
        p = subprocess.Popen([A.render, scene(PATH_SCENE), "--frames", "2000", "-o", "f_%04d.png", "--size", "160x90"],
                             cwd=w, stdin=subprocess.DEVNULL, stderr=subprocess.PIPE)
        # At a different moment each time: after 2 to 10 frames.
        wait_for(lambda: len(os.listdir(w)) >= 2 + n, 30)
        p.send_signal(sig)
        _, err = p.communicate(timeout=30)
        names = sorted(os.listdir(w))
        check(p.returncode == 128 + sig, "%s: exit %s, expected %d: %s" % (sig.name, p.returncode, 128 + sig, err))
        check(all(name.startswith("f_") and name.endswith(".png") for name in names),
              "%s left %s" % (sig.name, [x for x in names if not x.startswith("f_")]))
        check(names == ["f_%04d.png" % i for i in range(len(names))], "%s: frames not contiguous" % sig.name)
        check(all(is_png(os.path.join(w, name)) for name in names), "%s: a frame is not a whole PNG" % sig.name)
        for name in names:
            os.remove(os.path.join(w, name))


def case_signals_video(w):
    """A signal during --video stops ffmpeg and leaves no clip and no hidden temporary."""
    os.mkdir(os.path.join(w, "bin"))
    ffmpeg = os.path.join(w, "bin", "ffmpeg")
    with open(ffmpeg, "w") as f:
        f.write("#!/bin/sh\necho $$ > %s/ffmpeg.pid\nfor last in \"$@\"; do :; done\nexec /bin/cat > \"$last\"\n" % w)
    os.chmod(ffmpeg, 0o755)
    out = os.path.join(w, "out")
    os.mkdir(out)
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        env = dict(os.environ, PATH=os.path.join(w, "bin"))
        p = subprocess.Popen([A.render, scene(PATH_SCENE), "--video", "clip.mp4", "--frames", "100000",
                              "--size", "160x90"], cwd=out, env=env, stdin=subprocess.DEVNULL, stderr=subprocess.PIPE)
        pidfile = os.path.join(w, "ffmpeg.pid")
        wait_for(lambda: os.path.exists(pidfile) and any(n.startswith(".") for n in os.listdir(out)), 30)
        time.sleep(0.3)
        p.send_signal(sig)
        _, err = p.communicate(timeout=30)
        check(p.returncode == 128 + sig, "%s: exit %s: %s" % (sig.name, p.returncode, err))
        check(os.listdir(out) == [], "%s left %s" % (sig.name, os.listdir(out)))
        with open(pidfile) as f:
            pid = int(f.read())
        check(wait_for(lambda: not os.path.exists("/proc/%d" % pid) or
                       open("/proc/%d/stat" % pid).read().split()[2] == "Z", 5),
              "%s: ffmpeg (pid %d) still runs" % (sig.name, pid))
        os.remove(pidfile)


def case_signals_window(w):
    """SIGTERM, SIGINT or SIGHUP to the window: exit 128+signal, nothing left behind."""
    if not os.path.exists(A.xvfb_run or ""):
        return SKIP
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        before = snapshot(w)
        # The shell records the lab's own exit status: xvfb-run's is its
        # command's, unless its own clean-up after the command loses a race
        # with the X server it stops ("problem while cleaning up temporary
        # directory", exit 5, seen once in a fresh-clone run), which says
        # nothing of gimbal-lab.
        # (Job control on, so that the lab started in the background does
        # not inherit an ignored SIGINT, which it would rightly keep.)
        p = subprocess.Popen([A.xvfb_run, "-a", "-s", "-screen 0 1280x800x24", "bash", "-c",
                              'set -m; "$0" "$@" & echo $! > lab.pid; wait $!; echo $? > lab.status', A.lab, scene(LOCK),
                              "--window-size", "640x400", "--frames", "1000000", "--dump-orientations", "dump.json"],
                             cwd=w, stdin=subprocess.DEVNULL, stderr=subprocess.PIPE, env=lab_env([A.lab], None))
        pidfile = os.path.join(w, "lab.pid")
        wait_for(lambda: os.path.exists(pidfile) and open(pidfile).read().endswith("\n"), 30)
        time.sleep(2.0)  # drawing frames by now
        with open(os.path.join(w, "lab.pid")) as f:
            os.kill(int(f.read()), sig)
        _, err = p.communicate(timeout=30)
        status_file = os.path.join(w, "lab.status")
        status = open(status_file).read().strip() if os.path.exists(status_file) else "none"
        check(status == str(128 + sig), "%s: exit %s (xvfb-run %s): %s" % (sig.name, status, p.returncode, err))
        os.remove(os.path.join(w, "lab.pid"))
        if os.path.exists(status_file):
            os.remove(status_file)
        unchanged(w, before, "a signal to gimbal-lab")


def case_fifo_inputs(w):
    """A FIFO as a scene, model or script is refused at once in every program."""
    for name in ("scene.json", "model.glb", "script.txt"):
        os.mkfifo(os.path.join(w, name))
    before = snapshot(w)
    fifo = ": is a FIFO (named pipe), not a regular file"
    expect([A.render, "scene.json", "-o", "o.png"] + SMALL, w, 1, RENDER + "scene.json" + fifo, timeout=10)
    expect([A.render, "--model", "model.glb", "-o", "o.png"] + SMALL, w, 1, RENDER + "model.glb" + fifo, timeout=10)
    if os.path.exists(A.xvfb_run or ""):
        expect(lab(["scene.json", "--frames", "1"]), w, 1, "gimbal-lab: scene.json" + fifo, timeout=30)
        expect(lab(["--model", "model.glb", "--frames", "1"]), w, 1, "gimbal-lab: model.glb" + fifo, timeout=30)
        expect(lab(["--script", "script.txt", "--frames", "1"]), w, 2, "gimbal-lab: script.txt" + fifo, timeout=30)
    unchanged(w, before, "FIFO inputs")


def case_standard_output(w):
    """Output that does not reach standard output is an error in all three programs."""
    full = open("/dev/full", "wb")
    cases = [
        [A.render, "--help"], [A.render, "--gl-info"], [A.render, scene(LOCK), "--bench", "2"] + SMALL,
        [A.convert, "--help"], [A.convert, "--quat", "1", "0", "0", "0"],
        [A.convert, "--json", "--quat", "1", "0", "0", "0"], [A.convert, "optimise", "--preset", "lock"],
        [A.lab, "--help"],
    ]
    for cmd in cases:
        prog = os.path.basename(cmd[0])
        expect(cmd, w, 1, prog + ": standard output: No space left on device", stdout=full)

        def closed():
            os.close(1)
        expect(cmd, w, 1, prog + ": standard output: Bad file descriptor", stdout=None, preexec=closed)
    batch = open(os.path.join(w, "in.jsonl"), "w+b")
    batch.write(b'{"quat": [1, 0, 0, 0]}\n')
    batch.seek(0)
    code, _, err = run([A.convert, "--batch"], w, stdin=batch, stdout=full)
    check(code == 1 and err.decode().startswith("gimbal-convert: cannot write the output: No space left on device"),
          "--batch >/dev/full: exit %s, %r" % (code, err))
    batch.seek(0)
    expect([A.convert, "--batch"], w, 1, "gimbal-convert: standard output: Bad file descriptor", stdin=batch,
           stdout=None, preexec=lambda: os.close(1))
    batch.close()
    os.remove(os.path.join(w, "in.jsonl"))
    # A program that prints nothing does not fail for a closed stdout, and
    # its PNG does not receive what would have gone there.
    code, _, err = run([A.render, scene(LOCK), "-o", "x.png"] + SMALL, w, stdout=None, preexec=lambda: os.close(1))
    check(code == 0 and err == b"", "a render with stdout closed: exit %s, %r" % (code, err))
    check(is_png(os.path.join(w, "x.png")), "x.png is not a whole PNG")


def case_checked_numbers(w):
    """Every number on every command line is parsed strictly: no wrap, no trailing characters."""
    usage = " (see gimbal-render --help)"
    for size, problem in (("4294967312x16", "--size: 4294967312x16 is outside 16x16 to 8192x8192"),
                          ("4294967312x4294967312", "--size: 4294967312x4294967312 is outside 16x16 to 8192x8192"),
                          ("64x64x", '--size: expected WxH such as 1280x720, got "64x64x"'),
                          (" 64x64", '--size: expected WxH such as 1280x720, got " 64x64"'),
                          ("-64x64", '--size: expected WxH such as 1280x720, got "-64x64"')):
        expect([A.render, scene(LOCK), "-o", "o.png", "--size", size], w, 2, RENDER + problem + usage)
    expect([A.render, scene(PATH_SCENE), "-o", "f%d.png", "--frames", "99999999999999999999"], w, 2,
           RENDER + '--frames: expected a whole number from 1 to 100000, got "99999999999999999999"' + usage)
    expect([A.render, scene(PATH_SCENE), "-o", "o.png", "--t", "0x1"], w, 2,
           RENDER + '--t: expected a number in [0, 1], got "0x1"' + usage)
    expect([A.lab, "--window-size", "4294967312x300"], w, 2,
           'gimbal-lab: --window-size: expected WxH from 200x200 to 16384x16384, got "4294967312x300" '
           "(see gimbal-lab --help)")
    expect([A.lab, "--frames", "4294967297"], w, 2,
           'gimbal-lab: --frames: expected a whole number from 1 to 1000000, got "4294967297" (see gimbal-lab --help)')
    expect([A.convert, "optimise", "--max-iter", "4294967297"], w, 2,
           'gimbal-convert: --max-iter: "4294967297" is not a whole number from 1 to 1000000; '
           "see gimbal-convert --help")
    check(os.listdir(w) == [], "left %s" % os.listdir(w))


def case_names(w):
    """Long names, the root folder, and the mode of a replaced file."""
    long_name = "n" * 246 + ".png"  # 250 bytes, under the 255 a name may have
    code, _, err = run([A.render, scene(LOCK), "-o", long_name] + SMALL, w)
    check(code == 0 and os.listdir(w) == [long_name], "a 250-byte name: exit %s, %s, %r" % (code, os.listdir(w), err))
    os.remove(os.path.join(w, long_name))
    root_before = sorted(n for n in os.listdir("/") if n.startswith("."))
    expect([A.render, scene(LOCK), "-o", "/"] + SMALL, w, 1, RENDER + "/: cannot write: does not name a file")
    check(sorted(n for n in os.listdir("/") if n.startswith(".")) == root_before, "-o / made a file in /")
    out = os.path.join(w, "private.png")
    with open(out, "wb") as f:
        f.write(b"old")
    os.chmod(out, 0o600)
    code, _, err = run([A.render, scene(LOCK), "-o", "private.png"] + SMALL, w)
    check(code == 0 and stat.S_IMODE(os.stat(out).st_mode) == 0o600,
          "replacing a 0600 file left mode %o" % stat.S_IMODE(os.stat(out).st_mode))
    old = os.umask(0o027)
    try:
        code, _, err = run([A.render, scene(LOCK), "-o", "new.png"] + SMALL, w)
    finally:
        os.umask(old)
    mode = stat.S_IMODE(os.stat(os.path.join(w, "new.png")).st_mode)
    check(code == 0 and mode == 0o640, "a new file under umask 027 has mode %o, expected 640" % mode)


def case_scene_model_outside(w):
    """A scene's model outside its folder is refused by the window too (gimbal-render: tests/bad)."""
    if not os.path.exists(A.xvfb_run or ""):
        return SKIP
    os.mkdir(os.path.join(w, "lecture"))
    with open(os.path.join(w, "secret.glb"), "wb") as f:
        f.write(b"not for the scene")
    with open(os.path.join(w, "lecture", "evil.json"), "w") as f:
        f.write('{"gimbal_lab_scene": 1, "model": "../secret.glb"}')
    before = snapshot(w)
    expect(lab(["lecture/evil.json", "--frames", "1"]), w, 1,
           'gimbal-lab: lecture/evil.json: model: "../secret.glb" leaves the scene\'s folder ("..")', timeout=60)
    unchanged(w, before, "a scene reaching outside its folder")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    global A
    p = argparse.ArgumentParser()
    for flag in ("--render", "--lab", "--convert", "--scenes", "--model"):
        p.add_argument(flag, required=True)
    p.add_argument("--xvfb-run", default="")
    p.add_argument("--sanitized", action="store_true")
    p.add_argument("case", choices=sorted(CASES))
    A = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="files_") as work:
        status = CASES[A.case](work)
    if status == SKIP:
        print("skipped: %s cannot run here" % A.case)
        return SKIP
    if FAILURES:
        print("FAIL %s:\n  %s" % (A.case, "\n  ".join(FAILURES)))
        return 1
    print("ok %s: %s" % (A.case, CASES[A.case].__doc__))
    return 0


if __name__ == "__main__":
    sys.exit(main())
