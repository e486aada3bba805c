#!/usr/bin/python3
"""CI test of the Python scripting example (docs/examples/pca_slider.py).

Runs the example on iv/networks/pca.iv and checks the field values it reports and the PNGs it
writes: the PCA model (12 TFs, one kept component with thesis Table 7.3's 95.6%), the slider moving
only the vessel trapezoid, images of the right size that differ between slider positions, and the
image at the network's own slider position matching tests/reference/network-pca.png (PSNR).
Exits 0 when every check passes, 1 when one fails, 77 (skipped) without Pivy.
"""

import math
import os
import struct
import sys
import tempfile
import zlib

from pivy_checks import SOURCE, check, failures  # first: sys.path and the skip without Pivy
sys.path.insert(0, os.path.join(SOURCE, "docs", "examples"))
import shapetf  # noqa: E402
import pca_slider  # noqa: E402


def read_rgb(path):
    """Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what simage and ShapeTF write) to RGB rows
    top to bottom; (None, 0, 0) when it cannot."""
    try:
        with open(path, "rb") as f:
            blob = f.read()
    except OSError:
        return None, 0, 0
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        return None, 0, 0
    pos, idat, header = 8, b"", None
    while pos < len(blob):
        length = struct.unpack(">I", blob[pos:pos + 4])[0]
        kind, body = blob[pos + 4:pos + 8], blob[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    if header is None:
        return None, 0, 0
    w, h, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        return None, 0, 0
    raw = zlib.decompress(idat)
    stride = w * channels
    rows, prev = [], bytearray(stride)
    for y in range(h):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = prev[i]
            upleft = prev[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - upleft
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - upleft)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else upleft)) & 255
        rows.append(bytes(line))
        prev = line
    rgb = bytearray()
    for line in rows:
        if channels == 3:
            rgb += line
        else:
            for i in range(0, stride, 4):
                rgb += line[i:i + 3]
    return bytes(rgb), w, h


def psnr(a, b):
    mse = sum((x - y) ** 2 for x, y in zip(a, b)) / float(len(a))
    return float("inf") if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def mean_difference(a, b):
    return sum(abs(x - y) for x, y in zip(a, b)) / float(len(a))


def main():
    out = tempfile.mkdtemp(prefix="shapetf-python-")
    network = os.path.join(SOURCE, "iv", "networks", "pca.iv")
    model, results = pca_slider.run(out, network, positions=(0.1, 0.9))
    check(model["numTFs"] == 12, "SoPCA holds the twelve CTA TFs")
    check(model["numEigenvectors"] == 1, "one component is kept")
    share = model["percentages"][0]
    check(abs(share - 95.62) < 0.01, "the first component keeps 95.62%% of the variance (%.4f)" % share)

    low, high = results[0]["vessel"], results[1]["vessel"]
    check(low != high, "the slider moves the vessel trapezoid: %s -> %s" % (low, high))
    check(high[4] > low[4], "its opacity rises along the first component (%.4f -> %.4f)" % (low[4], high[4]))

    a, wa, ha = read_rgb(results[0]["png"])
    b, wb, hb = read_rgb(results[1]["png"])
    check(a is not None and b is not None, "both PNGs read back")
    if a is None or b is None:
        return 1
    check((wa, ha) == (320, 150) and (wb, hb) == (320, 150), "the PNGs are 320 x 150")
    lit = sum(1 for i in range(0, len(b), 3) if b[i] + b[i + 1] + b[i + 2] > 180) / float(wb * hb)
    check(lit > 0.05, "the image shows the volume and the editor (%.1f%% lit)" % (lit * 100))
    diff = mean_difference(a, b)
    check(diff > 0.2, "the slider move changes the image (mean difference %.3f)" % diff)

    # Back to the network's own slider position: the image is the stored reference.
    root = shapetf.read_iv(network)
    root.ref()
    rest = os.path.join(out, "rest.png")
    shapetf.render_png(root, rest, 320, 150)
    root.unref()
    r, _, _ = read_rgb(rest)
    ref, wr, hr = read_rgb(os.path.join(SOURCE, "tests", "reference", "network-pca.png"))
    check(ref is not None and r is not None and (wr, hr) == (320, 150), "the reference reads back")
    if ref is not None and r is not None:
        value = psnr(r, ref)
        check(value > 30.0, "the rendered network matches tests/reference/network-pca.png (PSNR %.1f dB)" % value)
    print("%s: %d failure(s)" % ("FAILED" if failures else "PASSED", len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
