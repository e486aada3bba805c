#!/usr/bin/env python3
"""Independent expected values for tests/data/RealVolumeTests.cpp.

Reads the shared data with the Python standard library only (gzip, struct), and the JPEG 2000
DICOM series with GDCM's command-line tools for the headers and fragments (gdcmdump, gdcmraw from
Debian's libgdcm-tools) and OpenJPEG's opj_decompress (libopenjp2-tools) for the pixels, so that
none of it goes through ShapeTF's readers. Prints dimensions, value ranges and sample voxels.
Usage: expected_values.py [DATA_DIR]   (default ../shared/data)
"""
import gzip, os, re, struct, subprocess, sys, tempfile

DATA = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../../shared/data")
POINTS = {"headsq": [(0, 0, 0), (32, 32, 46), (20, 40, 10), (63, 63, 92), (10, 30, 60)],
          "aneurism": [(0, 0, 0), (128, 96, 128), (192, 176, 128), (112, 96, 160), (128, 112, 160), (255, 255, 255)],
          "ct_cropped": [(0, 0, 0), (60, 63, 82), (30, 90, 120), (119, 125, 163)],
          "example_ct_sm": [(0, 0, 0), (61, 50, 15), (20, 80, 5), (121, 100, 29)],
          "siemens-j2k": [(0, 0, 0), (256, 256, 0), (256, 300, 10), (100, 400, 19), (511, 511, 19)],
          "CT_small": [(0, 0, 0), (64, 64, 0), (30, 90, 0), (127, 127, 0)]}

def report(name, dims, values, scale=1.0, offset=0.0):
    nx, ny, nz = dims
    print(name, "dims", dims, "min", min(values) * scale + offset, "max", max(values) * scale + offset)
    for (x, y, z) in POINTS[name]:
        print("  voxel", (x, y, z), values[(z * ny + y) * nx + x] * scale + offset)

def headsq():
    vals = []
    for k in range(1, 94):
        data = open(os.path.join(DATA, "headsq", "quarter.%d" % k), "rb").read()
        vals += struct.unpack("<%dh" % (len(data) // 2), data)
    report("headsq", (64, 64, 93), vals)

def aneurism():
    data = gzip.open(os.path.join(DATA, "aneurism", "aneurism.raw.gz")).read()
    report("aneurism", (256, 256, 256), data)

def nifti(name):
    raw = gzip.open(os.path.join(DATA, "totalseg", name + ".nii.gz")).read()
    dims = struct.unpack("<3h", raw[42:48])
    slope, inter = struct.unpack("<2f", raw[112:120])
    off = int(struct.unpack("<f", raw[108:112])[0])
    n = dims[0] * dims[1] * dims[2]
    vals = struct.unpack("<%dh" % n, raw[off:off + 2 * n])
    print(name, "pixdim", struct.unpack("<3f", raw[80:92]), "slope", slope, "inter", inter)
    report(name, dims, vals, slope if slope else 1.0, inter if slope else 0.0)

def dump(path):
    return subprocess.run(["gdcmdump", path], capture_output=True, text=True).stdout

def field(text, tag):
    m = re.search(r"\(%s\) \w\w \[([^\]]*)\]" % tag, text)
    return m.group(1).strip() if m else None

def j2k():
    folder = os.path.join(DATA, "dicom", "siemens-j2k")
    slices = []
    with tempfile.TemporaryDirectory() as tmp:
        for f in sorted(os.listdir(folder)):
            text = dump(os.path.join(folder, f))
            ipp = [float(v) for v in field(text, "0020,0032").split("\\")]
            inter = float(field(text, "0028,1052")); slope = float(field(text, "0028,1053"))
            subprocess.run(["gdcmraw", "-i", os.path.join(folder, f), "-o", os.path.join(tmp, "f.j2k"), "-S"], check=True)
            os.rename(os.path.join(tmp, "f.j2k0"), os.path.join(tmp, "f.j2k"))
            subprocess.run(["opj_decompress", "-i", os.path.join(tmp, "f.j2k"), "-o", os.path.join(tmp, "f.pgm")],
                           check=True, capture_output=True)
            pgm = open(os.path.join(tmp, "f.pgm"), "rb").read()
            parts = re.match(rb"P5\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s+(\d+)\s", pgm)
            w, h = int(parts.group(1)), int(parts.group(2))
            pix = struct.unpack(">%dH" % (w * h), pgm[parts.end():parts.end() + 2 * w * h])
            slices.append((ipp[2], [p * slope + inter for p in pix], field(text, "0028,0030")))
    slices.sort(key=lambda s: s[0])
    print("siemens-j2k z positions", slices[0][0], "..", slices[-1][0], "pixel spacing", slices[0][2])
    report("siemens-j2k", (512, 512, len(slices)), [v for s in slices for v in s[1]])

def ct_small():
    path = os.path.join(DATA, "dicom", "CT_small.dcm")
    raw = open(path, "rb").read()
    text = dump(path)
    at = raw.rfind(b"\xe0\x7f\x10\x00OW\x00\x00")
    n = struct.unpack("<I", raw[at + 8:at + 12])[0]
    vals = struct.unpack("<%dh" % (n // 2), raw[at + 12:at + 12 + n])
    inter = float(field(text, "0028,1052")); slope = float(field(text, "0028,1053"))
    print("CT_small spacing", field(text, "0028,0030"), "thickness", field(text, "0018,0050"))
    report("CT_small", (128, 128, 1), vals, slope, inter)

headsq(); aneurism(); nifti("ct_cropped"); nifti("example_ct_sm"); j2k(); ct_small()
