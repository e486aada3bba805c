"""Shared pieces of the peer benchmark: PNG reading and writing, PSNR, frame statistics, the table.

Only the standard library and numpy, so that the smoke test can check them where VTK is missing.
"""

import math
import os
import statistics
import struct
import zlib

import numpy as np

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def write_png(path, rgb):
    """Writes an (height, width, 3) uint8 array, row 0 at the top, as an 8-bit RGB PNG."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"{path}: expected an (height, width, 3) image, got shape {rgb.shape}")
    height, width, _ = rgb.shape
    rows = np.concatenate([np.zeros((height, 1), np.uint8), rgb.reshape(height, width * 3)], axis=1)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    data = PNG_SIGNATURE + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)) + chunk(b"IEND", b"")
    tmp = f"{path}.tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def _unfilter(kind, line, prior, bpp):
    if kind == 0:
        return line
    if kind == 2:
        return (line.astype(np.uint16) + prior).astype(np.uint8)
    out = line.astype(np.int32)
    if kind == 1:
        for i in range(bpp, out.size):
            out[i] = (out[i] + out[i - bpp]) & 0xFF
        return out.astype(np.uint8)
    up = prior.astype(np.int32)
    for i in range(out.size):
        left = out[i - bpp] if i >= bpp else 0
        if kind == 3:
            out[i] = (out[i] + ((left + up[i]) >> 1)) & 0xFF
        elif kind == 4:
            corner = up[i - bpp] if i >= bpp else 0
            p = left + up[i] - corner
            pa, pb, pc = abs(p - left), abs(p - up[i]), abs(p - corner)
            pred = left if pa <= pb and pa <= pc else (up[i] if pb <= pc else corner)
            out[i] = (out[i] + pred) & 0xFF
        else:
            raise ValueError(f"PNG filter type {kind} is not one of 0-4")
    return out.astype(np.uint8)


def read_png(path):
    """Reads an 8-bit RGB or RGBA, non-interlaced PNG; returns (height, width, 3) uint8, row 0 at the top."""
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(PNG_SIGNATURE):
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos : pos + 8])
        body = data[pos + 8 : pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if header is None:
        raise ValueError(f"{path}: no IHDR chunk")
    width, height, depth, color, _, _, interlace = header
    if depth != 8 or color not in (2, 6) or interlace != 0:
        raise ValueError(f"{path}: only 8-bit RGB/RGBA non-interlaced PNGs are read (depth {depth}, colour type {color})")
    bpp = 3 if color == 2 else 4
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), np.uint8)
    stride = width * bpp + 1
    if raw.size != stride * height:
        raise ValueError(f"{path}: image data has {raw.size} bytes, expected {stride * height}")
    raw = raw.reshape(height, stride)
    image = np.empty((height, width * bpp), np.uint8)
    prior = np.zeros(width * bpp, np.uint8)
    for y in range(height):
        prior = image[y] = _unfilter(int(raw[y, 0]), raw[y, 1:], prior, bpp)
    return image.reshape(height, width, bpp)[:, :, :3]


def psnr(image, reference):
    """PSNR in dB of two equally sized 8-bit images over all pixels and channels; inf when equal."""
    a, b = np.asarray(image, np.float64), np.asarray(reference, np.float64)
    if a.shape != b.shape:
        raise ValueError(f"PSNR of images of different sizes: {a.shape} and {b.shape}")
    mse = float(np.mean((a - b) ** 2))
    return math.inf if mse == 0.0 else 10.0 * math.log10(255.0 * 255.0 / mse)


def frame_stats(milliseconds):
    """Median, min and max of per-frame times."""
    if not milliseconds:
        raise ValueError("no frames to summarize")
    return {"median": statistics.median(milliseconds), "min": min(milliseconds), "max": max(milliseconds), "n": len(milliseconds)}


def summarize(blocks):
    """One renderer's block outputs (the JSON objects of peer_shapetf / peer_vtk.py) to figures."""
    frames = sorted((f for b in blocks for f in b["frames"]), key=lambda f: f["index"])
    indices = [f["index"] for f in frames]
    if len(set(indices)) != len(indices):
        raise ValueError(f"frame indices repeat across blocks: {indices}")
    stats = frame_stats([f["ms"] for f in frames])
    changes = [b["tf_change_ms"] for b in blocks if b.get("tf_change_ms") is not None]
    stats["tf_change_ms"] = statistics.median(changes) if changes else None
    # In frames of the changed TF at the same view where the block timed one (a lower opacity
    # lengthens the rays, so the changed TF's frame is not the timed frames' cost), else of the
    # median frame.
    changed = [b["tf_changed_frame_ms"] for b in blocks if b.get("tf_changed_frame_ms") is not None]
    yardstick = statistics.median(changed) if changed and len(changed) == len(changes) else stats["median"]
    stats["tf_changed_frame_ms"] = statistics.median(changed) if changed else None
    stats["tf_change_frames"] = stats["tf_change_ms"] / yardstick if changes else None
    stats["samples"] = statistics.median(f["samples"] for f in frames)
    return stats


def _fmt(value, digits=0):
    if value is None:
        return "n/a"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    return f"{value:.{digits}f}"


def format_table(rows):
    """A Markdown table; rows: dicts with volume, shading, renderer, stats (summarize()) and psnr."""
    lines = [
        "| volume, TF | shading | renderer | frame ms median (min-max) | TF change ms (frames) | PSNR vs own 8x, dB | samples/ray |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        s = r["stats"]
        change = "n/a" if s["tf_change_ms"] is None else f"{_fmt(s['tf_change_ms'])} ({_fmt(s['tf_change_frames'], 2)})"
        lines.append(
            f"| {r['volume']} | {'on' if r['shading'] else 'off'} | {r['renderer']} | {_fmt(s['median'])} "
            f"({_fmt(s['min'])}-{_fmt(s['max'])}) | {change} | {_fmt(r.get('psnr'), 1)} | {_fmt(s['samples'])} |"
        )
    return "\n".join(lines)


def read_lut_csv(path):
    """`shapetf lut` CSV to (values, rgb (n, 3), alpha (n,)), entries in order."""
    with open(path) as f:
        header = f.readline().strip()
        if header != "index,value,r,g,b,a":
            raise ValueError(f"{path}: first line is {header!r}, expected 'index,value,r,g,b,a'")
        rows = [line.split(",") for line in f if line.strip()]
    table = np.array(rows, np.float64)
    if table.ndim != 2 or table.shape[1] != 6 or len(table) < 2:
        raise ValueError(f"{path}: expected at least two rows of six numbers")
    if not np.array_equal(table[:, 0], np.arange(len(table))):
        raise ValueError(f"{path}: the index column is not 0, 1, 2, ...")
    return table[:, 1].copy(), table[:, 2:5].copy(), table[:, 5].copy()


def format_side_by_side(rows):
    """One line per volume and shading: each renderer's median frame ms (and its PSNR against its own
    8x image), and how many times faster ShapeTF's fastest renderer is than VTK's fastest."""
    renderers = list(dict.fromkeys(r["renderer"] for r in rows))
    groups = {}
    for r in rows:
        groups.setdefault((r["volume"], r["shading"]), {})[r["renderer"]] = r
    head = "| volume, TF | shading | " + " | ".join(f"{name} ms (dB)" for name in renderers) + " | fastest ShapeTF / fastest VTK |"
    lines = [head, "|" + "---|" * (len(renderers) + 3)]
    for (volume, shading), by_name in groups.items():
        cells = []
        for name in renderers:
            r = by_name.get(name)
            cells.append("n/a" if r is None else f"{_fmt(r['stats']['median'])} ({_fmt(r.get('psnr'), 1)})")
        ours = [r["stats"]["median"] for n, r in by_name.items() if not n.startswith("vtk") and not n.endswith("-baseline")]
        theirs = [r["stats"]["median"] for n, r in by_name.items() if n.startswith("vtk")]
        ratio = "n/a"
        if ours and theirs:
            speedup = min(theirs) / min(ours)
            ratio = f"{speedup:.2f}x faster" if speedup >= 1 else f"{1 / speedup:.2f}x slower"
        lines.append(f"| {volume} | {'on' if shading else 'off'} | " + " | ".join(cells) + f" | {ratio} |")
    return "\n".join(lines)
