#!/usr/bin/python3
"""Issue 16 from Python: the 2D-TF classes (SoTrapezoid2D, SoTFParams2D, SoLUT2D, SoGradientVolume)
are ``shapetf.<name>`` classes like every other ShapeTF class; iv/networks/tf2d.iv reads, and its
SoLut holds N * M = 2^bitsUsed * gradientEntries entries; a network built in Python
(SoTFParams2D -> SoLUT2D -> SoLut) follows a change of M; in iv/networks/pca2d.iv a PCA slider set
from Python writes a 2D TF (the vessel primitive's gradient band moves, every position in [0, 1]).
Exits 0 when every check passes, 1 when one fails, 77 (skipped) without Pivy."""

import os
import sys

from pivy_checks import SOURCE, check, failures  # first: sys.path and the skip without Pivy
from pivy import coin  # noqa: E402
import shapetf  # noqa: E402


names = set(shapetf.classes())
check({"SoTrapezoid2D", "SoTFParams2D", "SoLUT2D", "SoGradientVolume"} <= names,
      "classes() lists the 2D-TF classes")
check(isinstance(shapetf.SoLUT2D(), coin.SoEngine), "SoLUT2D is a Pivy SoEngine")
check(isinstance(shapetf.SoGradientVolume(), coin.SoNode), "SoGradientVolume is a Pivy SoNode")

# The shipped network: 4096 value entries x 256 gradient rows reach the renderer's SoLut.
root = shapetf.read_iv(os.path.join(SOURCE, "iv", "networks", "tf2d.iv"))
root.ref()
lut = shapetf.find(root, "SoLut")
check(lut is not None, "tf2d.iv holds an SoLut")
n = 2 ** shapetf.field(lut, "bitsUsed").getValue()
m = shapetf.field(lut, "gradientEntries").getValue()
check(n == 4096 and m == 256, "SoLut N x M = %d x %d" % (n, m))
check(shapetf.field(lut, "arrayAlpha").getNum() == n * m and shapetf.field(lut, "arrayColor").getNum() == n * m,
      "SoLut arrays hold N * M entries: %d" % shapetf.field(lut, "arrayAlpha").getNum())
check(shapetf.find(root, "SoGradientVolume") is not None, "tf2d.iv holds an SoGradientVolume")
root.unref()

# The same chain built in Python, small: 2^8 values x 16 rows, then 32 rows.
params = shapetf.SoTFParams2D()
params.ref()
shapetf.field(params, "bitsUsed").setValue(8)
primitive = shapetf.SoTrapezoid2D()
for name, value in (("lowerLeft", 0.2), ("upperLeft", 0.3), ("upperRight", 0.4), ("lowerRight", 0.5),
                    ("height", 0.5), ("gradientLowerLeft", 0.0), ("gradientUpperLeft", 0.0),
                    ("gradientUpperRight", 0.25), ("gradientLowerRight", 0.5)):
    shapetf.field(primitive, name).setValue(value)
shapetf.field(params, "trapezoids").set1Value(0, primitive)
engine = shapetf.SoLUT2D()
engine.ref()
shapetf.field(engine, "params").setValue(params)
shapetf.field(engine, "bitsUsed").connectFrom(shapetf.field(params, "bitsUsed"))
shapetf.field(engine, "gradientEntries").setValue(16)
lut = shapetf.SoLut()
lut.ref()
shapetf.field(lut, "arrayAlpha").connectFrom(engine.getOutput(coin.SbName("arrayAlpha")))
shapetf.field(lut, "arrayColor").connectFrom(engine.getOutput(coin.SbName("arrayColor")))
shapetf.field(lut, "gradientEntries").connectFrom(shapetf.field(engine, "gradientEntries"))
alpha = shapetf.field(lut, "arrayAlpha")
check(alpha.getNum() == 256 * 16, "Python-built SoLut: %d entries (256 x 16)" % alpha.getNum())
# Value 0.35 (entry 89) is inside the plateau; row 0 is in the gradient plateau, row 15 beyond it.
check(abs(alpha[0 * 256 + 89] - 0.5) < 1e-5 and alpha[15 * 256 + 89] == 0.0,
      "row 0 holds the plateau (%g), row 15 nothing (%g)" % (alpha[89], alpha[15 * 256 + 89]))
shapetf.field(engine, "gradientEntries").setValue(32)
check(alpha.getNum() == 256 * 32 and shapetf.field(lut, "gradientEntries").getValue() == 32,
      "M = 32 reaches the SoLut: %d entries" % alpha.getNum())
lut.unref()
engine.unref()
params.unref()

# PCA over the twelve 2D expert TFs: the sliders write the SoTFParams2D (nine values a primitive).
root = shapetf.read_iv(os.path.join(SOURCE, "iv", "networks", "pca2d.iv"))
root.ref()
pca = coin.SoNode.getByName(coin.SbName("PCA"))
tf = coin.SoNode.getByName(coin.SbName("TF"))
check(pca is not None and tf is not None, "pca2d.iv names its SoPCA PCA and its SoTFParams2D TF")
vessels = shapetf.field(tf, "trapezoids")[1]
bands = []
for s in (0.0, 1.0):
    shapetf.field(pca, "sliders").set1Value(0, s)
    band = [shapetf.field(vessels, n).getValue() for n in
            ("gradientLowerLeft", "gradientUpperLeft", "gradientUpperRight", "gradientLowerRight")]
    bands.append(band)
    check(all(0.0 <= v <= 1.0 for v in band) and band[0] <= band[1] <= band[2] <= band[3],
          "slider 0 at %g: vessel gradient band %s ordered inside [0, 1]" % (s, ["%.3f" % v for v in band]))
check(abs(bands[0][3] - bands[1][3]) > 0.01,
      "the first slider moves the vessel band's upper gradient edge: %.3f -> %.3f" % (bands[0][3], bands[1][3]))
root.unref()
print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
