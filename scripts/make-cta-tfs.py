#!/usr/bin/env python3
"""Writes iv/tf/cta_01.iv .. cta_12.iv: the twelve CTA transfer functions of the thesis (7.2).

Each holds the bone ramp [0.4662, 1, 0.5451, 1, 1] (black to white along its left slope) and the
vessel trapezoid of Table 7.2 for that data set (black to red along both slopes), in the
parameter order [lowerLeft, lowerRight, upperLeft, upperRight, height]. The primitives are named
by tissue ("bone", "vessels"; SoTrapezoid.tissue), which the per-tissue PCA models and the TF
commands (docs/semantic.md) use; the name is no PCA parameter.
"""
import os

VESSELS = [
    (0.2801, 0.3051, 0.2894, 0.3005, 0.2274),
    (0.2893, 0.3656, 0.3198, 0.3243, 0.1130),
    (0.2705, 0.3069, 0.2830, 0.2935, 0.2012),
    (0.2790, 0.3253, 0.3023, 0.3113, 0.3498),
    (0.2743, 0.3243, 0.2914, 0.3077, 0.3761),
    (0.2745, 0.3431, 0.2967, 0.3243, 0.2449),
    (0.2926, 0.3589, 0.3198, 0.3243, 0.1399),
    (0.2856, 0.3202, 0.2924, 0.3103, 0.2099),
    (0.2773, 0.3178, 0.3023, 0.3113, 0.5772),
    (0.3097, 0.3599, 0.3198, 0.3292, 0.1662),
    (0.2949, 0.3635, 0.3198, 0.3243, 0.1487),
    (0.2794, 0.3132, 0.2926, 0.3003, 0.1853),
]
BONE = (0.4662, 1.0, 0.5451, 1.0, 1.0)
BONE_COLORS = "0 0 0, 0.5 0.5 0.5, 1 1 1, 1 1 1, 1 1 1, 1 1 1"
VESSEL_COLORS = "0 0 0, 0.5 0 0, 1 0 0, 1 0 0, 0.5 0 0, 0 0 0"


def trapezoid(params, colors, simple, tissue):
    ll, lr, ul, ur, h = params
    return (f"    SoTrapezoid {{\n"
            f"      lowerLeft {ll:g}\n      lowerRight {lr:g}\n"
            f"      upperLeft {ul:g}\n      upperRight {ur:g}\n      height {h:g}\n"
            f"      isSimple {'TRUE' if simple else 'FALSE'}\n"
            f"      colors [ {colors} ]\n"
            f"      tissue \"{tissue}\"\n    }}")


def main():
    out_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "iv", "tf")
    os.makedirs(out_dir, exist_ok=True)
    for i, vessel in enumerate(VESSELS, start=1):
        text = (f"#Inventor V2.1 ascii\n\n"
                f"# CTA_{i} of the thesis (Table 7.2): bone ramp and vessel trapezoid, 12-bit CT in HU.\n"
                f"SoTFParams1D {{\n  trapezoids [\n"
                f"{trapezoid(BONE, BONE_COLORS, True, 'bone')},\n"
                f"{trapezoid(vessel, VESSEL_COLORS, False, 'vessels')}\n  ]\n"
                f"  dataRange -1024 3072\n  bitsUsed 12\n  units HOUNSFIELD\n}}\n")
        with open(os.path.join(out_dir, f"cta_{i:02d}.iv"), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
