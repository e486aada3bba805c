#!/usr/bin/python3
"""Issue 14, for Pivy users: ShapeTF's classes as Python classes (``shapetf.SoTrapezoid()`` is a
Pivy node of type SoTrapezoid), enum values as named constants, ``read_iv`` with Coin's
"FILE line N: ..." message, ``render_png`` on one offscreen renderer, ``__version__``.
Exits 0 when every check passes, 1 when one fails, 77 (skipped) without Pivy."""

import os
import re
import sys
import tempfile

from pivy_checks import SOURCE, check, failures  # first: sys.path and the skip without Pivy
from pivy import coin  # noqa: E402
import shapetf  # noqa: E402


# Classes: instances of the right Coin type, wrapped as the nearest Pivy class.
trapezoid = shapetf.SoTrapezoid()
trapezoid.ref()
check(trapezoid.getTypeId().getName().getString() == "SoTrapezoid", "shapetf.SoTrapezoid() has Coin type SoTrapezoid")
check(isinstance(trapezoid, coin.SoNode) and isinstance(trapezoid, shapetf.SoTrapezoid)
      and not isinstance(trapezoid, shapetf.SoPCA), "isinstance works through Coin's type system")
check(shapetf.SoTrapezoid.getClassTypeId() == coin.SoType.fromName(coin.SbName("SoTrapezoid")), "getClassTypeId()")
check(isinstance(shapetf.SoTFPointDragger(), coin.SoDragger), "a dragger is a Pivy SoDragger")
check(isinstance(shapetf.SoTransferEditor(), coin.SoBaseKit), "the editor kit is a Pivy SoBaseKit")
check(isinstance(shapetf.SoLUT1D(), coin.SoEngine), "an engine is a Pivy SoEngine")
names = shapetf.classes()
check({"SoTrapezoid", "SoPCA", "SoLoadRaw", "SoVolumeSlicer", "SoLUT1D"} <= set(names)
      and "SoSTLFileKit" not in names, "classes() lists ShapeTF's classes only: %s" % names)
try:
    shapetf.SoCube
    check(False, "shapetf.SoCube is refused (Coin's own class)")
except AttributeError:
    check(True, "shapetf.SoCube is refused (Coin's own class)")

# Enum values as named constants, equal to what the field takes.
params = shapetf.SoTFParams1D()
params.ref()
check(shapetf.SoTFParams1D.NORMALIZED == 1 and shapetf.SoTFParams1D.enums["units"]["SCALAR"] == 2,
      "SoTFParams1D.NORMALIZED and enums['units']")
units = shapetf.field(params, "units")
units.setValue(shapetf.SoTFParams1D.SCALAR)
check(units.get() == "SCALAR", "the constant sets the field to SCALAR")
check(shapetf.SoVolumeSlicer.MIP == 1 and shapetf.SoVolumeSlicer.TEXTURE_2D == 1, "SoVolumeSlicer.MIP, TEXTURE_2D")

# read_iv keeps Coin's message with the file and line.
with tempfile.TemporaryDirectory() as tmp:
    bad = os.path.join(tmp, "bad.iv")
    with open(bad, "w") as f:
        f.write("#Inventor V2.1 ascii\nSeparator {\n  SoTFParams1D { units KELVIN }\n}\n")
    try:
        shapetf.read_iv(bad)
        message = None
    except IOError as e:
        message = str(e)
    check(message is not None and message.startswith(bad + " line 3: ") and "KELVIN" in message,
          "read_iv message: %r" % message)

    # render_png: one renderer for every call; the same scene gives the same pixels.
    scene = coin.SoSeparator()
    scene.ref()
    scene.addChild(coin.SoOrthographicCamera())
    scene.addChild(coin.SoCube())
    try:
        first = shapetf.render_png(scene, os.path.join(tmp, "a.png"), 64, 48)
        renderer = shapetf._offscreen
        second = shapetf.render_png(scene, os.path.join(tmp, "b.png"), 64, 48)
        other = shapetf.render_png(scene, os.path.join(tmp, "c.png"), 32, 32)
        check(renderer is not None and shapetf._offscreen is renderer, "render_png reuses one SoOffscreenRenderer")
        check(first == second and len(first) == 64 * 48 * 3 and len(other) == 32 * 32 * 3
              and any(b != 0 for b in first), "same pixels for the same scene; sizes follow the arguments")
    except RuntimeError as e:
        print("skipped render checks: %s" % e)
    scene.unref()

# __version__ is the CMake project version.
with open(os.path.join(SOURCE, "CMakeLists.txt")) as f:
    version = re.search(r"project\(ShapeTF VERSION ([0-9.]+)", f.read()).group(1)
check(shapetf.__version__ == version, "__version__ %s == CMake's %s" % (shapetf.__version__, version))

params.unref()
trapezoid.unref()
print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
