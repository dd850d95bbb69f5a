#!/usr/bin/env python3
"""run_bad.py — runs one case of the bad-input corpus (expected.txt) and
checks what it must do: exactly the exit status the manifest gives, the
expected message as the one line of stderr (or line 2 of --batch output),
within --seconds, within --memory-mb, and nothing left or changed in the
folder it ran in, in the corpus folder and in its temporary folder (TMPDIR
points at an empty folder of its own): no output image, no temporary file,
nothing a URI's shell command made, no corpus file touched.

  run_bad.py --manifest expected.txt --corpus DIR --render gimbal-render
             --convert gimbal-convert --scene GOOD.json --name FILE
             [--sanitized] [--seconds S] [--memory-mb M]

Memory is bounded by RLIMIT_AS; a sanitized binary reserves terabytes of
address space for its shadow memory, so with --sanitized the bound is
AddressSanitizer's hard_rss_limit_mb instead.
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "files"))
from folder_snapshot import snapshot  # noqa: E402


# 400 bytes of message and the program's name, the path and the batch JSON.
MAX_LINE_BYTES = 512


def load_case(manifest, name):
    with open(manifest, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            kind, file, status, expected = line.split("\t", 3)
            if file == name:
                return kind, int(status), expected
    sys.exit("run_bad.py: no case %r in %s" % (name, manifest))


def main():
    p = argparse.ArgumentParser()
    for flag in ("--manifest", "--corpus", "--render", "--convert", "--scene", "--name"):
        p.add_argument(flag, required=True)
    p.add_argument("--sanitized", action="store_true")
    p.add_argument("--seconds", type=float, default=5.0)
    p.add_argument("--memory-mb", type=int, default=1024)
    a = p.parse_args()
    kind, status, expected = load_case(a.manifest, a.name)

    stdin = subprocess.DEVNULL
    if kind == "model":
        path = os.path.join(a.corpus, "models", a.name)
        command = [a.render, a.scene, "--model", path, "-o", "OUT.png", "--size", "64x64"]
        prefix = "gimbal-render: "
    elif kind == "scene":
        path = os.path.join(a.corpus, "scenes", a.name)
        command = [a.render, path, "-o", "OUT.png", "--size", "64x64"]
        prefix = "gimbal-render: "
    elif kind == "batch":
        path = os.path.join(a.corpus, "convert", a.name)
        command = [a.convert, "--batch"]
        stdin = open(path, "rb")
        prefix = ""
    elif kind == "args":
        path = os.path.join(a.corpus, "convert", a.name)
        with open(path, encoding="utf-8") as f:
            command = [a.convert] + f.read().splitlines()
        prefix = "gimbal-convert: "
    elif kind == "trace":
        path = os.path.join(a.corpus, "recordings", a.name)
        command = [a.convert, "trace", path, "--summary-only"]
        if os.path.exists(path + ".args"):
            with open(path + ".args", encoding="utf-8") as f:
                command += f.read().splitlines()
        prefix = "gimbal-convert: "
    elif kind == "render":
        path = os.path.join(a.corpus, "render", a.name)
        with open(path, encoding="utf-8") as f:
            command = [a.render] + f.read().splitlines()
        prefix = "gimbal-render: "
    else:
        sys.exit("run_bad.py: unknown kind %r" % kind)
    expected = expected.replace("{path}", path).replace("{corpus}", a.corpus)

    env = dict(os.environ)
    limit_bytes = a.memory_mb * 1024 * 1024
    preexec = None
    if a.sanitized:
        env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":hard_rss_limit_mb=%d" % a.memory_mb
    else:
        def preexec():
            resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))

    failures = []
    corpus_before = snapshot(a.corpus, contents=False)
    with tempfile.TemporaryDirectory(prefix="bad_") as work, tempfile.TemporaryDirectory(prefix="bad_tmp_") as tmp:
        env["TMPDIR"] = tmp
        start = time.monotonic()
        try:
            run = subprocess.run(command, cwd=work, stdin=stdin, capture_output=True, env=env,
                                 timeout=a.seconds, preexec_fn=preexec)
        except subprocess.TimeoutExpired:
            print("FAIL %s: still running after %.0f s: %s" % (a.name, a.seconds, " ".join(command)))
            return 1
        elapsed = time.monotonic() - start
        left = sorted(os.listdir(work))
        left_in_tmp = sorted(os.listdir(tmp))
    corpus_after = snapshot(a.corpus, contents=False)
    stdout = run.stdout.decode("utf-8", "replace")
    stderr = run.stderr.decode("utf-8", "replace")

    if run.returncode != status:
        failures.append("exit status %d, expected %d%s" % (run.returncode, status,
                                                           " (a crash or a sanitizer report)"
                                                           if run.returncode < 0 or run.returncode > 2 else ""))
    if "Sanitizer" in stderr or "runtime error:" in stderr:
        failures.append("sanitizer report on stderr")
    if left:
        failures.append("left files behind: %s" % ", ".join(left))
    if left_in_tmp:
        failures.append("left files in TMPDIR: %s" % ", ".join(left_in_tmp))
    if corpus_after != corpus_before:
        changed = sorted(set(corpus_after.items()) ^ set(corpus_before.items()))
        failures.append("changed the corpus folder: %s" % ", ".join(sorted({name for name, _ in changed}))[:500])
    # Messages quote at most an excerpt of what a file held (io/messages.h).
    for stream, text in (("stderr", run.stderr), ("stdout", run.stdout)):
        for line in text.splitlines():
            if len(line) > MAX_LINE_BYTES:
                failures.append("a %s line of %d bytes (at most %d): %r..." %
                                (stream, len(line), MAX_LINE_BYTES, line[:200]))
    if kind == "batch":
        lines = stdout.splitlines()
        if len(lines) != 3:
            failures.append("expected 3 output lines, got %d" % len(lines))
        else:
            if lines[1] != expected:
                failures.append("line 2 is\n    %s\n  expected\n    %s" % (lines[1], expected))
            for n in (0, 2):
                if not lines[n].startswith('{"quat":'):
                    failures.append("line %d is not a conversion: %s" % (n + 1, lines[n]))
        if stderr:
            failures.append("unexpected stderr: %s" % stderr)
    else:
        lines = stderr.splitlines()
        if len(lines) != 1:
            failures.append("expected one line on stderr, got %d:\n%s" % (len(lines), stderr[:2000]))
        elif lines[0] != prefix + expected:
            failures.append("stderr is\n    %s\n  expected\n    %s%s" % (lines[0][:2000], prefix, expected))

    if failures:
        print("FAIL %s (%s): %s" % (a.name, " ".join(command), "\n  ".join(failures)))
        return 1
    print("ok %s: exit %d in %.2f s: %s" % (a.name, run.returncode, elapsed,
                                             (lines[1] if kind == "batch" else lines[0])[:300]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
