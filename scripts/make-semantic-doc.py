#!/usr/bin/env python3
"""Regenerates the measured part of docs/semantic.md: for each TF command on iv/tf/cta_01.iv the
parameter change, the LUT change and a render before | after (docs/images/semantic/*.png), and
the effect of `constrain` with the PCA model of the twelve CTA TFs.

    usage: scripts/make-semantic-doc.py [BUILD_DIR] [DATA_DIR]

Renders the TotalSegmentator CT angiography (DATA_DIR/totalseg/ct_cropped.nii.gz, true HU) when
present, else the built-in phantom. Needs the built `shapetf` and ImageMagick's `convert`.
"""
import csv
import io
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "..", "shared", "data")
CLI = os.path.join(BUILD, "viewers", "shapetf")
TF = os.path.join(ROOT, "iv", "tf", "cta_01.iv")
DOC = os.path.join(ROOT, "docs", "semantic.md")
IMAGES = os.path.join(ROOT, "docs", "images", "semantic")
NAMES = ["lowerLeft", "lowerRight", "upperLeft", "upperRight", "height"]
TISSUES = ["bone", "vessels"]
COMMANDS = [
    ("show", "show the vessels"),
    ("hide", "hide the bone"),
    ("more-opaque", "make the vessels more opaque"),
    ("less-opaque", "make the vessels much more transparent"),
    ("sharpen", "sharpen the vessels"),
    ("soften", "soften the arteries much"),
    ("widen", "widen the vessels by 50%"),
    ("narrow", "narrow the contrast slightly"),
    ("shift-up", "shift the vessels up 50 HU"),
    ("shift-down", "shift bone down 100 HU"),
    ("reset", "reset"),
]


def run(*args):
    return subprocess.run([CLI, *args], check=True, capture_output=True, text=True).stdout


def params(path):
    """Parameter vector and active flags of the first SoTFParams1D in `path` (read from the file text)."""
    defaults = {"lowerLeft": 0.25, "lowerRight": 0.75, "upperLeft": 0.375, "upperRight": 0.625, "height": 1.0}
    blocks = re.findall(r"SoTrapezoid \{(.*?)\n\s*\}", open(path).read(), re.S)
    vectors, active = [], []
    for block in blocks:
        found = {n: float(m.group(1)) for n in NAMES if (m := re.search(rf"\b{n} ([-0-9.e]+)", block))}
        vectors.append([found.get(n, defaults[n]) for n in NAMES])
        active.append("active FALSE" not in block)
    return vectors, active


def lut(path):
    rows = list(csv.DictReader(io.StringIO(run("lut", path))))
    return [(float(r["value"]), float(r["a"]), (float(r["r"]), float(r["g"]), float(r["b"]))) for r in rows]


def hu(p):
    return -1024.0 + p * 4096.0


def describe_params(before, after, active_before, active_after):
    parts = []
    for k, (b, a) in enumerate(zip(before, after)):
        for i, name in enumerate(NAMES):
            if abs(a[i] - b[i]) > 1e-6:
                if name == "height":
                    parts.append(f"{TISSUES[k]} height {b[i]:.4f} → {a[i]:.4f}")
                else:
                    parts.append(f"{TISSUES[k]} {name} {hu(b[i]):.1f} → {hu(a[i]):.1f} HU")
        if active_before[k] != active_after[k]:
            parts.append(f"{TISSUES[k]} active {'TRUE' if active_before[k] else 'FALSE'} → "
                         f"{'TRUE' if active_after[k] else 'FALSE'}")
    return "; ".join(parts) if parts else "none"


def describe_lut(before, after):
    changed = [(b[0], abs(a[1] - b[1])) for a, b in zip(after, before) if a[1] != b[1] or a[2] != b[2]]
    if not changed:
        return "none"
    return (f"{len(changed)} of {len(before)} entries, {changed[0][0]:.0f} .. {changed[-1][0]:.0f} HU, "
            f"max Δα {max(c[1] for c in changed):.4f}")


def render(tf, out, volume):
    args = ["render", "--tf", tf, "--size", "256x256", "--view", "30,20", "-o", out]
    args += ["--volume", volume] if volume else ["--phantom"]
    run(*args)


def main():
    volume = os.path.join(DATA, "totalseg", "ct_cropped.nii.gz")
    volume = volume if os.path.exists(volume) else None
    os.makedirs(IMAGES, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        base_params, base_active = params(TF)
        base_lut = lut(TF)
        before_png = os.path.join(tmp, "before.png")
        render(TF, before_png, volume)
        model = os.path.join(tmp, "model.iv")
        run("pca", "train", *[os.path.join(ROOT, "iv", "tf", f"cta_{i:02d}.iv") for i in range(1, 13)], "-o", model)
        for slug, command in COMMANDS:
            out = os.path.join(tmp, slug + ".iv")
            # "show" and "reset" act on an edited TF: hide / sharpen first, so they have work to do.
            start = TF
            if slug in ("show", "reset"):
                start = os.path.join(tmp, slug + "-start.iv")
                run("tf", "apply", TF, "hide the vessels" if slug == "show" else "sharpen all much", "-o", start)
            extra = ["--pca", model] if slug == "reset" else []
            status = run("tf", "apply", start, command, *extra, "-o", out).strip().split(": ", 1)[1]
            start_params, start_active = params(start)
            after_params, after_active = params(out)
            after_png = os.path.join(tmp, slug + ".png")
            render(out, after_png, volume)
            first = before_png
            if start != TF:
                first = os.path.join(tmp, slug + "-start.png")
                render(start, first, volume)
            subprocess.run(["convert", first, after_png, "+append", "-strip", os.path.join(IMAGES, slug + ".png")],
                           check=True)
            rows.append((command, start != TF, describe_params(start_params, after_params, start_active, after_active),
                         describe_lut(lut(start), lut(out)), slug, status))
        # constrain: commands with the model of the twelve CTA TFs.
        constrained = []
        for command in ["sharpen the vessels", "widen the vessels by 50%", "shift the vessels up 50 HU",
                        "make the vessels more opaque", "soften the vessels much"]:
            status = run("tf", "apply", TF, command, "--pca", model, "--constrain", "-o", os.path.join(tmp, "c.iv"))
            m = re.search(r"distance to its subspace ([-0-9.e]+) -> ([-0-9.e]+), moved ([-0-9.e]+)", status)
            constrained.append((command, m.group(1), m.group(2), m.group(3)))
    lines = ["<!-- measured:begin (scripts/make-semantic-doc.py writes this part) -->", "",
             f"Volume: {'TotalSegmentator CT angiography `totalseg/ct_cropped.nii.gz` (true HU)' if volume else 'the built-in phantom'}, "
             "256 x 256, view 30,20; left before, right after.", "",
             "| command | parameter change | LUT change (4096 entries) |", "|---|---|---|"]
    for command, edited, pchange, lchange, slug, status in rows:
        note = " (on CTA_1 after \"hide the vessels\")" if slug == "show" else (
            " (on CTA_1 after \"sharpen all much\", with --pca: back to the model mean)" if slug == "reset" else "")
        lines.append(f"| `{command}`{note} | {pchange} | {lchange} |")
    lines.append("")
    for command, edited, pchange, lchange, slug, status in rows:
        lines.append(f"**`{command}`** — ![{slug}](images/semantic/{slug}.png)")
        lines.append("")
    lines += ["With `constrain` on and the PCA model of the twelve CTA TFs (one component, keep 0.95); distances "
              "are Euclidean in parameter units (normalized positions, opacity):", "",
              "| command | distance of the command's result to the model subspace | after constraining | moved by the constraint |",
              "|---|---|---|---|"]
    for command, before, after, moved in constrained:
        lines.append(f"| `{command}` | {before} | {after} | {moved} |")
    lines += ["", "<!-- measured:end -->"]
    text = open(DOC).read()
    begin, end = text.index("<!-- measured:begin"), text.index("<!-- measured:end -->") + len("<!-- measured:end -->")
    open(DOC, "w").write(text[:begin] + "\n".join(lines) + text[end:])


if __name__ == "__main__":
    main()
