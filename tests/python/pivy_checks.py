"""What the Pivy tests of tests/python share: the source tree (SOURCE) with its python/ folder on
sys.path, the skip (exit 77) where Pivy is not importable, and check(), which prints each check
and collects the failed ones in `failures`. Imported first by each test (its own folder is on
sys.path when it runs as a script)."""

import os
import sys

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "python"))

try:
    from pivy import coin  # noqa: F401
except ImportError as e:
    print("skipped: Pivy is not importable (%s); install python3-pivy" % e)
    sys.exit(77)

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)
