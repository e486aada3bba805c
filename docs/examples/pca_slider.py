#!/usr/bin/python3
"""ShapeTF from Python: read the PCA network, connect a field, move the slider, render PNGs.

Run from the source tree after building (the module finds build/libShapeTF.so):

    PYTHONPATH=python /usr/bin/python3 docs/examples/pca_slider.py --out /tmp/pca

It prints one JSON line per slider position with the vessel trapezoid's parameters and the PNG
written for it.
"""

import argparse
import json
import os
import sys

import shapetf
from pivy import coin


def run(out_dir, network, positions=(0.1, 0.5, 0.9), width=320, height=150):
    root = shapetf.read_iv(network)
    root.ref()
    pca = coin.SoNode.getByName(coin.SbName("PCA"))
    tf = coin.SoNode.getByName(coin.SbName("TF"))
    if pca is None or tf is None:
        raise RuntimeError(network + " has no nodes named PCA and TF")

    # Field connections work from Python as in an .iv file: a global field drives the slider, so
    # a script (or a second program) can own the knob.
    knob = coin.SoDB.createGlobalField(coin.SbName("pcaKnob"), coin.SoSFFloat.getClassTypeId())
    shapetf.field(pca, "sliders").connectFrom(knob)

    model = {"numTFs": shapetf.field(pca, "numTFs").getValue(),
             "numEigenvectors": shapetf.field(pca, "numEigenvectors").getValue(),
             "percentages": [round(p, 4) for p in shapetf.field(pca, "percentages").getValues()]}
    print(json.dumps(model))
    results = []
    os.makedirs(out_dir, exist_ok=True)
    for s in positions:
        knob.setValue(s)  # SoPCA writes the output TF into the description at once
        vessel = coin.cast(shapetf.field(tf, "trapezoids")[1], "SoNode")
        params = [round(shapetf.field(vessel, f).getValue(), 5)
                  for f in ("lowerLeft", "lowerRight", "upperLeft", "upperRight", "height")]
        png = os.path.join(out_dir, "pca-slider-%.2f.png" % s)
        shapetf.render_png(root, png, width, height)
        results.append({"slider": s, "vessel": params, "png": png})
        print(json.dumps(results[-1]))
    shapetf.field(pca, "sliders").disconnect()
    root.unref()
    return model, results


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder for the PNG images")
    parser.add_argument("--network", default=os.path.join(here, "..", "..", "iv", "networks", "pca.iv"))
    args = parser.parse_args()
    run(args.out, args.network)
    return 0


if __name__ == "__main__":
    sys.exit(main())
