"""folder_snapshot.py — what a folder holds, entry by entry, so that a test
can show that a run left it as it was (tests/files, tests/bad).

snapshot(folder, contents=True): relative name -> a tuple that changes when
the entry does: ("link", target) for a symbolic link; ("file", mode, size,
SHA-256) for a regular file (mode, size, mtime and inode instead of the hash
when contents=False, for large folders that only need to be left alone);
(type, mode, device) for anything else.
"""
import hashlib
import os
import stat


def snapshot(folder, contents=True):
    seen = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = os.path.join(root, name)
            info = os.lstat(path)
            key = os.path.relpath(path, folder)
            if stat.S_ISLNK(info.st_mode):
                seen[key] = ("link", os.readlink(path))
            elif stat.S_ISREG(info.st_mode) and contents:
                with open(path, "rb") as f:
                    seen[key] = ("file", stat.S_IMODE(info.st_mode), info.st_size, hashlib.sha256(f.read()).hexdigest())
            elif stat.S_ISREG(info.st_mode):
                seen[key] = ("file", info.st_mode, info.st_size, info.st_mtime_ns, info.st_ino)
            else:
                seen[key] = (stat.S_IFMT(info.st_mode), stat.S_IMODE(info.st_mode), info.st_rdev)
    return seen
