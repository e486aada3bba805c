#!/usr/bin/python3
"""Smoke test of the peer benchmark's harness (bench/peers, docs/peers.md); the benchmark itself is
slow and not part of the test run.

    test_peers_smoke.py shapetf|driver|vtk PEER_SHAPETF SHAPETF_CLI WORKDIR

shapetf: peer_shapetf on a 32^3 phantom, 2 frames at 64 x 64: the JSON fields and their values
         (frame indices and angles, samples per ray from the sample distance, positive times, a TF
         change), the PNG, bad options, and --export (voxels, header, the changed TF's LUT).
driver:  run_peers.py's PNG, PSNR, statistics and table code on synthetic inputs with known answers,
         then the driver end to end on the phantom with the slicer only (needs numpy).
vtk:     peer_vtk.py with both VTK mappers on the exported phantom: the JSON, and an image that
         matches ShapeTF's frame (same camera and TF) far better than a black one (needs VTK, Xvfb).
Exits 0 when every check passes, 1 when one fails, 77 (skipped, with the reason) when a needed
package is missing.
"""

import json
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PEERS = os.path.join(SOURCE, "bench", "peers")
sys.path.insert(0, PEERS)
TF = os.path.join(SOURCE, "iv", "tf", "cta_01.iv")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def skip(why):
    print(f"skipped: {why}")
    sys.exit(77)


def run(command, env=None):
    return subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)


def orbit_samples(dims, spacing, azimuth, elevation, distance):
    az, el = math.radians(azimuth), math.radians(elevation)
    n = (math.sin(az) * math.cos(el), math.cos(az) * math.cos(el), -math.sin(el))
    length = math.sqrt(sum(c * c for c in n))
    extent = sum(abs(c / length) * d * s for c, d, s in zip(n, dims, spacing))
    return max(1, round(extent / (distance * min(spacing))))


def png_pixels_stdlib(path):
    """(width, height, bytes) of a filter-0 RGB PNG as ShapeTF writes it, with the standard library only."""
    with open(path, "rb") as f:
        data = f.read()
    width, height, depth, color = struct.unpack(">IIBB", data[16:26])
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos : pos + 8])
        if kind == b"IDAT":
            idat += data[pos + 8 : pos + 8 + length]
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = 1 + 3 * width
    rows = [raw[y * stride : (y + 1) * stride] for y in range(height)]
    assert depth == 8 and color == 2 and all(r[0] == 0 for r in rows), "not a filter-0 8-bit RGB PNG"
    return width, height, b"".join(r[1:] for r in rows)


def shapetf_side(peer, cli, work):
    png = os.path.join(work, "frame.png")
    base = [peer, "--phantom", "32", "--tf", TF, "--size", "64x64", "--azimuth", "10", "--azimuth-step", "2", "--elevation", "15"]
    done = run(base + ["--first-frame", "3", "--frames", "2", "--tf-change", "--png", png])
    check(done.returncode == 0, f"peer_shapetf renders 2 frames (rc {done.returncode}: {done.stderr.strip()[-300:]})")
    if done.returncode != 0:
        return
    out = json.loads(done.stdout)
    for field in ("side", "renderer", "node", "gl_renderer", "width", "height", "shading", "sample_distance_voxels", "volume",
                  "load_ms", "warmup_ms", "frames", "tf_change_ms", "tf_changed_frame_ms", "png"):
        check(field in out, f"the JSON has {field!r}")
    check(out["side"] == "shapetf" and out["renderer"] == "slicer" and out["node"] == "SoVolumeSlicer", "slicer is SoVolumeSlicer")
    check(bool(out["gl_renderer"]) and out["gl_renderer"] != "unknown", f"GL_RENDERER is named ({out['gl_renderer']})")
    check((out["width"], out["height"], out["shading"]) == (64, 64, False), "size and shading as asked")
    dims, spacing = out["volume"]["dims"], out["volume"]["spacing"]
    check(dims == [32, 32, 32] and abs(spacing[0] - 250.0 / 32) < 1e-3, f"the 32^3 phantom is described ({dims}, {spacing})")
    frames = out["frames"]
    check([f["index"] for f in frames] == [3, 4] and [f["azimuth"] for f in frames] == [16, 18],
          "frames 3 and 4 at azimuth 10 + 2 degrees a frame")
    check(all(0.0 < f["ms"] < 60000.0 for f in frames) and out["warmup_ms"] > 0.0, "frame and warm-up times are positive")
    expected = [orbit_samples(dims, spacing, f["azimuth"], 15, 1.0) for f in frames]
    check([f["samples"] for f in frames] == expected, f"one slice per voxel along the view ({[f['samples'] for f in frames]} vs {expected})")
    check(out["tf_change_ms"] is not None and out["tf_change_ms"] > 0.0, "the TF change is timed")
    check(out["tf_changed_frame_ms"] is not None and out["tf_changed_frame_ms"] > 0.0, "a frame of the changed TF is timed")
    width, height, pixels = png_pixels_stdlib(png)
    lit = sum(1 for i in range(0, len(pixels), 3) if max(pixels[i : i + 3]) > 16)
    check((width, height) == (64, 64) and 200 < lit < 64 * 64, f"the PNG is 64 x 64 with the skull in it ({lit} lit pixels)")

    fine = run(base + ["--frames", "1", "--sample-distance", "0.5"])
    if fine.returncode == 0:
        got = json.loads(fine.stdout)["frames"][0]["samples"]
        check(got == orbit_samples(dims, spacing, 10, 15, 0.5), f"sample distance 0.5 gives twice the slices ({got})")
    else:
        check(False, f"--sample-distance 0.5 renders ({fine.stderr.strip()})")
    names = run([peer, "--list-renderers"]).stdout.split()
    check(names[:1] == ["slicer"], f"--list-renderers names the slicer first ({names})")
    if "raycast" in names:
        done = run(base + ["--renderer", "raycast", "--frames", "2", "--sample-distance", "0.5", "--tf-change"])
        got = json.loads(done.stdout) if done.returncode == 0 else {"node": done.stderr.strip(), "frames": []}
        check(got["node"].startswith("SoVolumeRaycaster") and got["sample_distance_voxels"] == 0.5 and len(got["frames"]) == 2
              and got["tf_change_ms"] > 0, f"--renderer raycast is SoVolumeRaycaster at the sample distance ({got['node']})")
    else:
        print("note: this build has no SoVolumeRaycaster; the raycast renderer is not checked")
    for bad, named in ((["--renderer", "nonsense"], "nonsense"), (["--frames", "0"], "--frames"), (["--size", "64"], "--size")):
        done = run(base + bad)
        check(done.returncode == 2 and named in done.stderr, f"{' '.join(bad)} is refused naming {named!r} ({done.stderr.strip()})")
    done = run([peer, "--volume", os.path.join(work, "missing.nrrd"), "--tf", TF])
    check(done.returncode == 1 and "missing.nrrd" in done.stderr, f"a missing volume is named ({done.stderr.strip()})")

    voxels, changed = os.path.join(work, "voxels.raw"), os.path.join(work, "changed.iv")
    done = run([peer, "--phantom", "32", "--tf", TF, "--export", voxels, "--changed-tf", changed])
    check(done.returncode == 0, f"--export works ({done.stderr.strip()})")
    if done.returncode != 0:
        return
    with open(voxels + ".json") as f:
        header = json.load(f)
    check(os.path.getsize(voxels) == 2 * 32 ** 3 and header["dims"] == [32, 32, 32], "the voxels are 32^3 uint16")
    check(header["valueOffset"] == -1024 and header["valueScale"] == 1, "the phantom's HU offset is exported")

    def max_alpha(path):
        done = run([cli, "lut", path])
        return max(float(line.split(",")[5]) for line in done.stdout.splitlines()[1:])

    check(abs(max_alpha(TF) - 1.0) < 1e-6 and abs(max_alpha(changed) - 0.8) < 1e-6,
          "the changed TF is the first trapezoid at 0.8 of its height (max alpha 1 -> 0.8)")


def encode_png_with_filter(rgb, kind):
    """A PNG of nested rows [[r, g, b, ...]] with every row filtered by `kind` (the decoder's inverse)."""
    height, stride = len(rgb), len(rgb[0])
    out, prior = b"", [0] * stride
    for row in rgb:
        line = []
        for i, x in enumerate(row):
            left = row[i - 3] if i >= 3 else 0
            up, corner = prior[i], prior[i - 3] if i >= 3 else 0
            if kind == 1:
                pred = left
            elif kind == 2:
                pred = up
            elif kind == 3:
                pred = (left + up) >> 1
            else:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                pred = left if pa <= pb and pa <= pc else (up if pb <= pc else corner)
            line.append((x - pred) & 0xFF)
        out += bytes([kind] + line)
        prior = row

    def chunk(k, d):
        return struct.pack(">I", len(d)) + k + d + struct.pack(">I", zlib.crc32(k + d) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", stride // 3, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(out)) + chunk(b"IEND", b"")


def driver_side(peer, cli, work):
    try:
        import numpy as np
    except ImportError as e:
        skip(f"numpy is not importable ({e}); install python3-numpy (bench/peers/install-peers.sh)")
    import peers_common as pc

    rng = np.random.default_rng(7)
    image = rng.integers(0, 256, (5, 4, 3), dtype=np.uint8)
    path = os.path.join(work, "roundtrip.png")
    pc.write_png(path, image)
    check(np.array_equal(pc.read_png(path), image), "write_png / read_png round trip")
    for kind in (1, 2, 3, 4):
        p = os.path.join(work, f"filter{kind}.png")
        with open(p, "wb") as f:
            f.write(encode_png_with_filter(image.reshape(5, 12).tolist(), kind))
        check(np.array_equal(pc.read_png(p), image), f"read_png undoes PNG filter {kind}")

    check(math.isinf(pc.psnr(image, image)), "PSNR of an image with itself is inf")
    plus_one = np.clip(image.astype(int) + 1, 0, 255).astype(np.uint8)
    flat = np.full((8, 8, 3), 100, np.uint8)
    check(abs(pc.psnr(flat, flat + 1) - 20 * math.log10(255)) < 1e-9, "a difference of 1 everywhere is 48.13 dB")
    check(abs(pc.psnr(flat, flat + 10) - (20 * math.log10(255) - 20)) < 1e-9, "a difference of 10 everywhere is 28.13 dB")
    check(pc.psnr(image, plus_one) > pc.psnr(image, 255 - image), "a closer image has the higher PSNR")
    try:
        pc.psnr(image, flat)
        check(False, "PSNR of different sizes is refused")
    except ValueError:
        check(True, "PSNR of different sizes is refused")

    blocks = [{"frames": [{"index": 2, "ms": 20.0, "samples": 10}, {"index": 3, "ms": 1000.0, "samples": 12}], "tf_change_ms": 35.0},
              {"frames": [{"index": 0, "ms": 10.0, "samples": 10}, {"index": 1, "ms": 30.0, "samples": 10}], "tf_change_ms": 25.0}]
    s = pc.summarize(blocks)
    check((s["median"], s["min"], s["max"], s["n"]) == (25.0, 10.0, 1000.0, 4), f"median/min/max of 4 frames ({s})")
    check(s["tf_change_ms"] == 30.0 and abs(s["tf_change_frames"] - 1.2) < 1e-12, "TF change: median ms and in frames")
    # With a frame of the changed TF per block, the change is counted in those frames.
    timed = [dict(b, tf_changed_frame_ms=m) for b, m in zip(blocks, (28.0, 22.0))]
    s = pc.summarize(timed)
    check(s["tf_changed_frame_ms"] == 25.0 and abs(s["tf_change_frames"] - 1.2) < 1e-12 and s["median"] == 25.0,
          "TF change in frames of the changed TF")
    timed = [dict(b, tf_changed_frame_ms=m) for b, m in zip(blocks, (40.0, 20.0))]
    check(abs(pc.summarize(timed)["tf_change_frames"] - 1.0) < 1e-12, "the changed TF's frame is the yardstick (30 / 30)")
    try:
        pc.summarize(blocks + [blocks[0]])
        check(False, "a frame measured twice is refused")
    except ValueError:
        check(True, "a frame measured twice is refused")
    table = pc.format_table([{"volume": "V", "shading": True, "renderer": "slicer", "stats": s, "psnr": 48.1308}])
    check("| V | on | slicer | 25 (10-1000) | 30 (1.20) | 48.1 | 10 |" in table, f"the table row ({table.splitlines()[-1]})")
    fast = dict(s, median=10.0)
    slow = dict(s, median=40.0)
    side = pc.format_side_by_side([{"volume": "V", "shading": False, "renderer": "slicer", "stats": slow, "psnr": 30.0},
                                   {"volume": "V", "shading": False, "renderer": "vtk-cpu", "stats": fast, "psnr": 31.0},
                                   {"volume": "V", "shading": False, "renderer": "raycast", "stats": dict(s, median=5.0), "psnr": 33.0}])
    check("| V | off | 40 (30.0) | 10 (31.0) | 5 (33.0) | 2.00x faster |" in side, f"the side-by-side row ({side.splitlines()[-1]})")
    side = pc.format_side_by_side([{"volume": "V", "shading": True, "renderer": "slicer", "stats": slow, "psnr": 30.0},
                                   {"volume": "V", "shading": True, "renderer": "vtk-gpu", "stats": fast, "psnr": 31.0}])
    check("| 4.00x slower |" in side, f"a slower ShapeTF is shown as slower ({side.splitlines()[-1]})")
    csv = os.path.join(work, "lut.csv")
    with open(csv, "w") as f:
        f.write("index,value,r,g,b,a\n0,-1024,0,0,0,0\n1,0,1,0.5,0,0.25\n")
    values, rgb, alpha = pc.read_lut_csv(csv)
    check(list(values) == [-1024, 0] and list(rgb[1]) == [1, 0.5, 0] and list(alpha) == [0, 0.25], "read_lut_csv")
    with open(csv, "w") as f:
        f.write("i,v\n")
    try:
        pc.read_lut_csv(csv)
        check(False, "a CSV with the wrong header is refused")
    except ValueError as e:
        check("lut.csv" in str(e), f"a CSV with the wrong header is refused naming the file ({e})")

    build = os.path.dirname(os.path.dirname(peer))
    out = os.path.join(work, "run")
    done = run([sys.executable, os.path.join(PEERS, "run_peers.py"), "--build", build, "--volumes", "phantom", "--phantom-size", "32",
                "--renderers", "slicer", "--shading", "off", "--frames", "3", "--block", "2", "--size", "64x64", "--out", out])
    check(done.returncode == 0, f"run_peers.py end to end ({done.stderr.strip()[-400:]})")
    if done.returncode == 0:
        with open(os.path.join(out, "results.json")) as f:
            result = json.load(f)
        row = result["rows"][0]
        check(len(result["rows"]) == 1 and row["stats"]["n"] == 3 and len(row["blocks"]) == 2, "3 frames in blocks of 2 and 1")
        check(row["stats"]["tf_change_ms"] > 0 and 10.0 < row["psnr"] < 80.0, f"TF change timed, PSNR vs 8x sane ({row['psnr']:.1f} dB)")
        check("| slicer |" in done.stdout and os.path.exists(os.path.join(out, "table.md")), "the table is printed and written")


def vtk_side(peer, cli, work):
    try:
        import numpy  # noqa: F401
        import vtk  # noqa: F401
    except ImportError as e:
        skip(f"VTK's Python bindings or numpy are not importable ({e}); install them with bench/peers/install-peers.sh")
    if not os.environ.get("DISPLAY") and not shutil.which("Xvfb"):
        skip("no X display and no Xvfb for Debian's GLX-only VTK")
    import peers_common as pc
    from run_peers import Display

    voxels, changed = os.path.join(work, "voxels.raw"), os.path.join(work, "changed.iv")
    frame = os.path.join(work, "shapetf.png")
    common = ["--size", "64x64", "--azimuth", "10", "--elevation", "15", "--frames", "2"]
    done = run([peer, "--phantom", "32", "--tf", TF, "--export", voxels, "--changed-tf", changed])
    ok = done.returncode == 0 and run([peer, "--phantom", "32", "--tf", TF, "--png", frame] + common).returncode == 0
    luts = [os.path.join(work, n) for n in ("lut.csv", "changed.csv")]
    for source, target in zip((TF, changed), luts):
        with open(target, "w") as f:
            f.write(run([cli, "lut", source]).stdout)
    check(ok, "the ShapeTF side exports and renders the phantom")
    display = Display(64, 64)
    try:
        for renderer, mapper in (("vtk-gpu", "vtkOpenGLGPUVolumeRayCastMapper"), ("vtk-cpu", "vtkFixedPointVolumeRayCastMapper")):
            png = os.path.join(work, f"{renderer}.png")
            done = run([sys.executable, os.path.join(PEERS, "peer_vtk.py"), "--voxels", voxels, "--lut", luts[0], "--changed-lut", luts[1],
                        "--tf-change", "--renderer", renderer, "--png", png] + common, display.env)
            check(done.returncode == 0, f"{renderer} renders ({done.stderr.strip()[-300:]})")
            if done.returncode != 0:
                continue
            out = json.loads(done.stdout)
            check(out["node"] == mapper and len(out["frames"]) == 2 and all(f["ms"] > 0 for f in out["frames"]),
                  f"{renderer}: {mapper}, 2 timed frames")
            check(out["tf_change_ms"] > 0 and out["frames"][1]["samples"] == orbit_samples([32] * 3, [250 / 32] * 3, 12, 15, 1.0),
                  f"{renderer}: TF change timed, samples as ShapeTF's")
            mine, theirs = pc.read_png(png), pc.read_png(frame)
            same, black = pc.psnr(mine, theirs), pc.psnr(mine, theirs * 0)
            check(same > black + 6.0, f"{renderer}: its image matches ShapeTF's ({same:.1f} dB) far better than black ({black:.1f} dB)")
    finally:
        display.close()


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in ("shapetf", "driver", "vtk"):
        print(__doc__)
        return 2
    mode, peer, cli, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    {"shapetf": shapetf_side, "driver": driver_side, "vtk": vtk_side}[mode](peer, cli, work)
    print(f"{mode}: {len(failures)} failed" if failures else f"{mode}: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
