#!/usr/bin/env python3
"""Draws docs/pca-sliders.png: the vessel trapezoid of iv/tf/pca_A.iv .. pca_F.iv (the PCA output
at slider s = 0, 0.2, ..., 1) over the twelve expert vessel trapezoids of iv/tf/cta_*.iv (grey).
Writes an SVG and converts it with ImageMagick's `convert`.
    usage: plot-pca-sliders.py OUT.png
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
FIELDS = ("lowerLeft", "lowerRight", "upperLeft", "upperRight", "height")
HU0, HU1 = -1024.0, 3072.0
X0, X1 = 20.0, 560.0          # plotted HU range
W, H, L, R, T, B = 900, 520, 70, 150, 30, 60


def vessel(path):
    text = open(path).read()
    blocks = re.findall(r"SoTrapezoid\s*{(.*?)}", text, re.S)
    if len(blocks) < 2:
        sys.exit(f"plot-pca-sliders.py: {path} has no second trapezoid")
    values = {}
    for name in FIELDS:
        m = re.search(rf"\b{name}\s+([-+0-9.eE]+)", blocks[1])
        if not m:
            sys.exit(f"plot-pca-sliders.py: {path}: no {name} in the vessel trapezoid")
        values[name] = float(m.group(1))
    return values


def px(hu):
    return L + (hu - X0) / (X1 - X0) * (W - L - R)


def py(alpha):
    return H - B - alpha * (H - T - B) / 0.6


def polyline(t, color, width, dash=""):
    hu = lambda p: HU0 + p * (HU1 - HU0)
    pts = [(hu(t["lowerLeft"]), 0), (hu(t["upperLeft"]), t["height"]), (hu(t["upperRight"]), t["height"]),
           (hu(t["lowerRight"]), 0)]
    d = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
    extra = f' stroke-dasharray="{dash}"' if dash else ""
    return f'<polyline points="{d}" fill="none" stroke="{color}" stroke-width="{width}"{extra}/>'


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs", "pca-sliders.png")
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="DejaVu Sans" font-size="14">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    for hu in range(50, 551, 50):
        svg.append(f'<line x1="{px(hu):.1f}" y1="{py(0):.1f}" x2="{px(hu):.1f}" y2="{py(0) + 5:.1f}" stroke="black"/>')
        svg.append(f'<text x="{px(hu):.1f}" y="{py(0) + 22:.1f}" text-anchor="middle">{hu}</text>')
    for a in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6):
        svg.append(f'<line x1="{L - 5}" y1="{py(a):.1f}" x2="{W - R}" y2="{py(a):.1f}" stroke="#ddd"/>')
        svg.append(f'<text x="{L - 10}" y="{py(a) + 5:.1f}" text-anchor="end">{a:.1f}</text>')
    svg.append(f'<line x1="{L}" y1="{py(0):.1f}" x2="{W - R}" y2="{py(0):.1f}" stroke="black"/>')
    svg.append(f'<text x="{(L + W - R) / 2}" y="{H - 15}" text-anchor="middle">data value (HU)</text>')
    svg.append(f'<text x="18" y="{(T + H - B) / 2}" transform="rotate(-90 18 {(T + H - B) / 2})" '
               f'text-anchor="middle">opacity</text>')
    for i in range(1, 13):
        svg.append(polyline(vessel(os.path.join(ROOT, "iv", "tf", f"cta_{i:02d}.iv")), "#aaaaaa", 1.2, "4,3"))
    colors = ["#1b9e77", "#66a61e", "#e6ab02", "#d95f02", "#e7298a", "#7570b3"]
    for k, letter in enumerate("ABCDEF"):
        svg.append(polyline(vessel(os.path.join(ROOT, "iv", "tf", f"pca_{letter}.iv")), colors[k], 2.5))
        y = T + 20 + 24 * k
        svg.append(f'<line x1="{W - R + 15}" y1="{y}" x2="{W - R + 45}" y2="{y}" stroke="{colors[k]}" stroke-width="3"/>')
        svg.append(f'<text x="{W - R + 52}" y="{y + 5}">{letter}  s = {0.2 * k:.1f}</text>')
    y = T + 20 + 24 * 6
    svg.append(f'<line x1="{W - R + 15}" y1="{y}" x2="{W - R + 45}" y2="{y}" stroke="#aaaaaa" stroke-dasharray="4,3"/>')
    svg.append(f'<text x="{W - R + 52}" y="{y + 5}">CTA 1-12</text>')
    svg.append("</svg>")
    with tempfile.NamedTemporaryFile("w", suffix=".svg", delete=False) as f:
        f.write("\n".join(svg))
        name = f.name
    try:
        subprocess.run(["convert", name, "-strip", out], check=True)
    finally:
        os.remove(name)


if __name__ == "__main__":
    main()
