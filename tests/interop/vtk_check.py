#!/usr/bin/env python3
"""Builds VTK's transfer functions from `shapetf export --format vtk` and compares them with the
LUT of `shapetf lut` at 1000 entries, for every TF file given (a folder: all its .iv files).

usage: vtk_check.py SHAPETF TF.iv|DIR... OUTDIR
Exits 77 (skipped) when VTK's Python module (Debian python3-vtk9) is not importable."""
import csv
import importlib.util
import io
import os
import subprocess
import sys

try:
    import vtkmodules.vtkCommonDataModel  # noqa: F401
    import vtkmodules.vtkRenderingCore  # noqa: F401
except ImportError:
    print("skipped: VTK's Python module is not installed (scripts/install-vtk-python.sh installs it)")
    sys.exit(77)

OPACITY_TOLERANCE = 1e-5       # float rounding of the LUT; the points themselves are exact
COLOR_TOLERANCE = 0.5 / 255 + 1e-5  # the colour polyline's tolerance


def main():
    shapetf, *inputs, outdir = sys.argv[1:]
    os.makedirs(outdir, exist_ok=True)
    files = []
    for item in inputs:
        if os.path.isdir(item):
            files += sorted(os.path.join(item, f) for f in os.listdir(item) if f.endswith(".iv"))
        else:
            files.append(item)
    if not files:
        print("no TF files given")
        return 1
    failures = 0
    for tf in files:
        stem = os.path.splitext(os.path.basename(tf))[0]
        script = os.path.join(outdir, stem + "_vtk.py")
        subprocess.run([shapetf, "export", "--format", "vtk", tf, "-o", script], check=True, capture_output=True)
        lut = subprocess.run([shapetf, "lut", tf], check=True, capture_output=True, text=True).stdout
        rows = list(csv.DictReader(io.StringIO(lut)))
        spec = importlib.util.spec_from_file_location(stem + "_vtk", script)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        color, opacity = module.build()
        n = len(rows)
        worst_a = worst_c = 0.0
        for k in range(1000):
            row = rows[round(k * (n - 1) / 999)]
            x = float(row["value"])
            worst_a = max(worst_a, abs(opacity.GetValue(x) - float(row["a"])))
            rgb = color.GetColor(x)
            worst_c = max(worst_c, *(abs(rgb[c] - float(row[name])) for c, name in enumerate("rgb")))
        ok = worst_a <= OPACITY_TOLERANCE and worst_c <= COLOR_TOLERANCE
        failures += not ok
        print("%-22s %s  max opacity error %.2e, max colour error %.2e (%d opacity, %d colour points)"
              % (stem, "ok  " if ok else "FAIL", worst_a, worst_c, opacity.GetSize(), color.GetSize()))
        prop = module.volume_property()
        if prop.GetScalarOpacity().GetSize() != opacity.GetSize():
            print("%s: volume_property() lost opacity points" % stem)
            failures += 1
    print("%d of %d TFs equal to their LUT in VTK" % (len(files) - failures, len(files)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
