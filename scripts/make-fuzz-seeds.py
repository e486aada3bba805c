#!/usr/bin/env python3
"""Writes the seed corpora of the volume-reader fuzz harnesses (tests/fuzz/corpus/{nrrd,nifti,raw,
dicom}): tiny generated volumes, none taken from ../shared/data."""
import os
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fuzz", "corpus")


def put(kind, name, data):
    os.makedirs(os.path.join(ROOT, kind), exist_ok=True)
    with open(os.path.join(ROOT, kind, name), "wb") as f:
        f.write(data)


def voxels16(n):
    return struct.pack("<%dh" % n, *[(-1000 + 300 * i) for i in range(n)])


def nrrd():
    head = b"NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nspacings: 0.5 0.5 2\nendian: little\nencoding: raw\n"
    put("nrrd", "attached.nrrd", head + b"\n" + voxels16(8))
    put("nrrd", "detached.nhdr", head + b"data file: data.raw\n\n")
    put("nrrd", "multifile.nhdr",
        b"NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 4 4 3\nencoding: raw\ndata file: slice.%d 1 3 1\n\n")
    put("nrrd", "ascii.nrrd", b"NRRD0004\ntype: float\ndimension: 3\nsizes: 2 1 1\nencoding: ascii\n\n1.5 -2\n")


def nifti():
    hdr = bytearray(348)
    struct.pack_into("<i", hdr, 0, 348)
    struct.pack_into("<8h", hdr, 40, 3, 2, 2, 2, 1, 1, 1, 1)       # dim
    struct.pack_into("<hh", hdr, 70, 4, 16)                         # datatype INT16, bitpix
    struct.pack_into("<8f", hdr, 76, 1, 0.8, 0.8, 3, 0, 0, 0, 0)     # pixdim
    struct.pack_into("<f", hdr, 108, 352.0)                         # vox_offset
    struct.pack_into("<ff", hdr, 112, 1.0, 0.0)                     # scl_slope, scl_inter
    hdr[344:348] = b"n+1\0"
    put("nifti", "int16.nii", bytes(hdr) + b"\0\0\0\0" + voxels16(8))


def raw():
    # 24 bytes of fields (see tests/fuzz/FuzzRaw.cpp), then the file.
    fields = struct.pack("<hhhBBhBB", 2, 2, 2, 3, 0, 0, 12, 0) + struct.pack("<ff", 1.0, -1024.0) + struct.pack("<hh", 2, 0)
    put("raw", "short.raw", fields + voxels16(8))
    gz = struct.pack("<hhhBBhBB", 4, 4, 1, 0, 2, 0, 8, 1) + struct.pack("<ff", 1.0, 0.0) + struct.pack("<hh", 1, 0)
    put("raw", "bytes-gz.raw", gz + bytes(range(16)))


def element(group, elem, vr, value):
    if vr in (b"OB", b"OW", b"SQ", b"UN"):
        return struct.pack("<HH", group, elem) + vr + b"\0\0" + struct.pack("<I", len(value)) + value
    return struct.pack("<HH", group, elem) + vr + struct.pack("<H", len(value)) + value


def text(s):
    b = s.encode()
    return b + (b" " if len(b) % 2 else b"")


def uid(s):
    b = s.encode()
    return b + (b"\0" if len(b) % 2 else b"")


def dicom():
    ts = uid("1.2.840.10008.1.2.1")
    meta_body = (element(0x0002, 0x0001, b"OB", b"\0\1") + element(0x0002, 0x0002, b"UI", uid("1.2.840.10008.5.1.4.1.1.2"))
                 + element(0x0002, 0x0003, b"UI", uid("1.2.3.4.5.6.7")) + element(0x0002, 0x0010, b"UI", ts))
    meta = element(0x0002, 0x0000, b"UL", struct.pack("<I", len(meta_body))) + meta_body
    us = lambda v: struct.pack("<H", v)
    data = (element(0x0008, 0x0016, b"UI", uid("1.2.840.10008.5.1.4.1.1.2"))
            + element(0x0008, 0x0018, b"UI", uid("1.2.3.4.5.6.7"))
            + element(0x0008, 0x0060, b"CS", text("CT"))
            + element(0x0020, 0x000E, b"UI", uid("1.2.3.4.5.6.8"))
            + element(0x0020, 0x0032, b"DS", text("0\\0\\0"))
            + element(0x0020, 0x0037, b"DS", text("1\\0\\0\\0\\1\\0"))
            + element(0x0028, 0x0002, b"US", us(1))
            + element(0x0028, 0x0004, b"CS", text("MONOCHROME2"))
            + element(0x0028, 0x0010, b"US", us(2))
            + element(0x0028, 0x0011, b"US", us(2))
            + element(0x0028, 0x0030, b"DS", text("0.5\\0.5"))
            + element(0x0028, 0x0100, b"US", us(16))
            + element(0x0028, 0x0101, b"US", us(12))
            + element(0x0028, 0x0102, b"US", us(11))
            + element(0x0028, 0x0103, b"US", us(0))
            + element(0x0028, 0x1052, b"DS", text("-1024"))
            + element(0x0028, 0x1053, b"DS", text("1"))
            + element(0x7FE0, 0x0010, b"OW", struct.pack("<4H", 24, 1024, 1100, 2048)))
    put("dicom", "ct-2x2.dcm", b"\0" * 128 + b"DICM" + meta + data)


if __name__ == "__main__":
    nrrd()
    nifti()
    raw()
    dicom()
