#!/usr/bin/python3
"""Issue 10 from Python: shapetf.read_iv refuses what is not Inventor ASCII before Pivy's Coin
reads it, with the file's name and what it looks like, instead of hanging in Coin's 3D Studio
importer (tests/fuzz/regressions/iv/). Reads a real TF as before. Exits 0 when every check passes,
1 when one fails, 77 (skipped) without Pivy. A hang fails the test by its ctest TIMEOUT."""

import os
import sys

from pivy_checks import SOURCE, check, failures  # first: sys.path and the skip without Pivy
import shapetf  # noqa: E402


def refused(path):
    try:
        shapetf.read_iv(path)
    except IOError as e:
        return str(e)
    return None


regressions = os.path.join(SOURCE, "tests", "fuzz", "regressions", "iv")
for name, looks_like in [("3ds-magic-mm02.3ds", "a 3D Studio (.3ds) file, not an Inventor file"),
                         ("3ds-truncated-version-chunk.3ds", "a 3D Studio (.3ds) file"),
                         ("3ds-gzip-compressed.3ds.gz", "a gzip-compressed 3D Studio (.3ds) file"),
                         ("binary-array-count-2g.iv", "an Inventor binary file"),
                         ("vrml2-inline.wrl", "a VRML 2.0 (VRML97) file")]:
    path = os.path.join(regressions, name)
    message = refused(path)
    check(message is not None and message.startswith(path + ": ") and looks_like in message,
          "read_iv(%s) refused: %r" % (name, message))

root = shapetf.read_iv(os.path.join(SOURCE, "iv", "tf", "cta_01.iv"))
root.ref()
check(root is not None and shapetf.find(root, "SoTFParams1D") is not None, "read_iv reads iv/tf/cta_01.iv")

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
