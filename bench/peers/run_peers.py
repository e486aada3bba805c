#!/usr/bin/python3
"""The peer benchmark: ShapeTF's renderers against VTK's on the same volume, TF, image size, camera
path and sample distance, alternating in one run (docs/peers.md).

    /usr/bin/python3 bench/peers/run_peers.py [--build build] [--volumes cta,aneurism,headsq]
        [--renderers slicer,raycast,vtk-gpu,vtk-cpu] [--shading off,on] [--frames 20] [--block 5]
        [--baseline-lib DIR]

Each renderer is a separate process per block of frames (bench/peers/peer_shapetf for ShapeTF's
nodes, peer_vtk.py for VTK's mappers) that times its frames inside itself after an untimed warm-up,
so start-up, loading and uploads are outside the figures. Blocks alternate between the renderers
(the order rotating each block), so that a machine shared with other work slows all of them alike.
After the frames, every renderer draws frame 0 again at 1/8 of the sample distance: the PSNR of its
frame 0 against that image is its sampling error. The table is printed as Markdown and written,
with every block's JSON, to OUT/results.json.
"""

import argparse
import datetime
import json
import os
import platform
import shlex
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import peers_common  # noqa: E402

SHAPETF_RENDERERS = ("slicer", "slicer-post", "raycast", "raycast-cpu", "raycast-gpu", "raycast-unrefined", "raycast-baseline")
# "raycast-baseline" is "raycast" with libShapeTF taken from --baseline-lib (e.g. a copy of main's):
# the same peer_shapetf against an older library, alternating with the rest, for before/after.
# "auto" measures these of them (raycast is the node's AUTO backend: the CPU one on llvmpipe).
AUTO_SHAPETF = ("slicer", "raycast")
VTK_RENDERERS = ("vtk-gpu", "vtk-cpu")


def volumes(data, phantom_size):
    return {
        "cta": ("TotalSegmentator CTA, `cta_01.iv`", ["--volume", f"{data}/totalseg/ct_cropped.nii.gz"], "iv/tf/cta_01.iv"),
        "aneurism": ("aneurism 256^3, `aneurism_vessels.iv`",
                     ["--volume", f"{data}/aneurism/aneurism.raw.gz", "--raw-dims", "256x256x256", "--raw-type", "uint8"],
                     "iv/tf/aneurism_vessels.iv"),
        # headsq stores about HU + 1024 (0 outside the field of view): shifted so that cta_01 sees HU.
        "headsq": ("head CT (headsq), `cta_01.iv`",
                   ["--volume", f"{data}/headsq/quarter.nhdr", "--value-offset", "-1024"], "iv/tf/cta_01.iv"),
        "phantom": (f"CT head phantom {phantom_size}^3, `cta_01.iv`", ["--phantom", str(phantom_size)], "iv/tf/cta_01.iv"),
    }


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=os.path.join(SOURCE, "build"), help="the CMake build folder (default: build)")
    p.add_argument("--data", default=os.environ.get("SHAPETF_DATA_DIR", os.path.join(SOURCE, "..", "shared", "data")))
    p.add_argument("--volumes", default="cta,aneurism,headsq", help="of cta, aneurism, headsq, phantom")
    p.add_argument("--phantom-size", type=int, default=128)
    p.add_argument("--renderers", default="auto", help="of slicer, raycast, vtk-gpu, vtk-cpu; auto: those this build and python have")
    p.add_argument("--shading", default="off,on")
    p.add_argument("--frames", type=int, default=20)
    p.add_argument("--block", type=int, default=5, help="frames per process; blocks alternate between renderers")
    p.add_argument("--size", default="512x512")
    p.add_argument("--sample-distance", type=float, default=1.0, help="in voxels of the smallest spacing")
    p.add_argument("--reference-factor", type=float, default=8.0, help="the reference samples this many times as densely")
    p.add_argument("--azimuth", type=float, default=20.0)
    p.add_argument("--azimuth-step", type=float, default=2.0)
    p.add_argument("--elevation", type=float, default=15.0)
    p.add_argument("--out", help="results folder (default BUILD/peers)")
    p.add_argument("--baseline-lib", help="a folder with another libShapeTF.so.0 for the renderer raycast-baseline")
    a = p.parse_args(argv)
    if a.frames < 1 or a.block < 1:
        p.error("--frames and --block must be at least 1")
    a.out = a.out or os.path.join(a.build, "peers")
    if "raycast-baseline" in a.renderers.split(",") and not (a.baseline_lib and os.path.isfile(os.path.join(a.baseline_lib, "libShapeTF.so.0"))):
        p.error("--renderers raycast-baseline needs --baseline-lib DIR holding libShapeTF.so.0")
    a.volume_list = [v for v in a.volumes.split(",") if v]
    known = volumes(a.data, a.phantom_size)
    for v in a.volume_list:
        if v not in known:
            p.error(f"--volumes: {v!r} is not one of {', '.join(known)}")
    a.shading_list = []
    for s in a.shading.split(","):
        if s not in ("off", "on"):
            p.error(f"--shading: {s!r} is not off or on")
        a.shading_list.append(s == "on")
    return a


def available_renderers(peer_exe):
    found = []
    names = subprocess.run([peer_exe, "--list-renderers"], capture_output=True, text=True, check=True).stdout.split()
    found += [r for r in AUTO_SHAPETF if r in names]
    if "raycast" not in found:
        print("run_peers: this build has no SoVolumeRaycaster; measuring the slicer only on the ShapeTF side", file=sys.stderr)
    try:
        import vtk  # noqa: F401

        found += list(VTK_RENDERERS)
    except ImportError:
        print("run_peers: vtk is not importable with this python (install: bench/peers/install-peers.sh); "
              "measuring ShapeTF only", file=sys.stderr)
    return found


class Display:
    """An Xvfb for the VTK processes when there is no X display (Debian's VTK 9.1 has GLX only)."""

    def __init__(self, width, height):
        self.process = None
        self.env = dict(os.environ)
        if os.environ.get("DISPLAY"):
            return
        read, write = os.pipe()
        self.process = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", f"{width + 64}x{height + 64}x24",
                                         "-nolisten", "tcp"], pass_fds=(write,), stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read) as f:
            number = f.readline().strip()
        if not number:
            raise SystemExit("run_peers: Xvfb did not start (is the xvfb package installed?)")
        self.env["DISPLAY"] = f":{number}"

    def close(self):
        if self.process:
            self.process.terminate()
            self.process.wait(timeout=30)


def run_json(command, env=None):
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=900)
    if done.returncode != 0:
        raise SystemExit(f"run_peers: {shlex.join(command)} failed ({done.returncode}):\n{done.stderr.strip()}")
    try:
        return json.loads(done.stdout)
    except json.JSONDecodeError as e:
        raise SystemExit(f"run_peers: {shlex.join(command)} printed no JSON ({e}):\n{done.stdout[:2000]}")


class Bench:
    def __init__(self, a):
        self.a = a
        self.peer = os.path.join(a.build, "bench", "peer_shapetf")
        self.cli = os.path.join(a.build, "viewers", "shapetf")
        for exe in (self.peer, self.cli):
            if not os.access(exe, os.X_OK):
                raise SystemExit(f"run_peers: {exe} is not built (cmake --build {a.build} --target peer_shapetf shapetf)")
        self.renderers = available_renderers(self.peer) if a.renderers == "auto" else a.renderers.split(",")
        for r in self.renderers:
            if r not in SHAPETF_RENDERERS + VTK_RENDERERS:
                raise SystemExit(f"run_peers: --renderers: {r!r} is not one of {', '.join(SHAPETF_RENDERERS + VTK_RENDERERS)}")
        self.shapetf_env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}  # EGL, no X
        os.makedirs(a.out, exist_ok=True)

    def export(self, key, volume_args, tf):
        folder = os.path.join(self.a.out, key)
        os.makedirs(folder, exist_ok=True)
        voxels, changed = os.path.join(folder, "voxels.raw"), os.path.join(folder, "changed-tf.iv")
        run_json([self.peer, *volume_args, "--tf", tf, "--export", voxels, "--changed-tf", changed], self.shapetf_env)
        luts = []
        for name, source in (("lut.csv", tf), ("changed-lut.csv", changed)):
            path = os.path.join(folder, name)
            done = subprocess.run([self.cli, "lut", source], capture_output=True, text=True)
            if done.returncode != 0:
                raise SystemExit(f"run_peers: shapetf lut {source} failed: {done.stderr.strip()}")
            with open(path, "w") as f:
                f.write(done.stdout)
            luts.append(path)
        return {"volume_args": volume_args, "tf": tf, "voxels": voxels, "lut": luts[0], "changed_lut": luts[1]}

    def command(self, renderer, inputs, shading, first, frames, distance, png, tf_change):
        a = self.a
        common = ["--size", a.size, "--sample-distance", repr(distance), "--azimuth", repr(a.azimuth),
                  "--azimuth-step", repr(a.azimuth_step), "--elevation", repr(a.elevation), "--first-frame", str(first),
                  "--frames", str(frames), "--renderer", renderer]
        common += ["--shading"] if shading else []
        common += ["--tf-change"] if tf_change else []
        common += ["--png", png] if png else []
        if renderer == "raycast-baseline":
            env = dict(self.shapetf_env, LD_LIBRARY_PATH=os.path.abspath(a.baseline_lib))
            common[common.index("--renderer") + 1] = "raycast"
            return [self.peer, *inputs["volume_args"], "--tf", inputs["tf"], *common], env
        if renderer in SHAPETF_RENDERERS:
            return [self.peer, *inputs["volume_args"], "--tf", inputs["tf"], *common], self.shapetf_env
        return ([sys.executable, os.path.join(HERE, "peer_vtk.py"), "--voxels", inputs["voxels"], "--lut", inputs["lut"],
                 "--changed-lut", inputs["changed_lut"], *common], self.display.env)

    def measure(self, key, label, inputs, shading):
        a = self.a
        folder = os.path.join(a.out, key, "shaded" if shading else "unshaded")
        os.makedirs(folder, exist_ok=True)
        blocks = {r: [] for r in self.renderers}
        starts = list(range(0, a.frames, a.block))
        for b, first in enumerate(starts):
            order = self.renderers[b % len(self.renderers):] + self.renderers[: b % len(self.renderers)]
            for r in order:
                png = os.path.join(folder, f"{r}-frame0.png") if first == 0 else None
                cmd, env = self.command(r, inputs, shading, first, min(a.block, a.frames - first), a.sample_distance, png, True)
                blocks[r].append(run_json(cmd, env))
        rows = []
        references = {}
        for r in self.renderers:
            ref = os.path.join(folder, f"{r}-reference.png")
            cmd, env = self.command(r, inputs, shading, 0, 1, a.sample_distance / a.reference_factor, ref, False)
            references[r] = run_json(cmd, env)
        for r in self.renderers:
            image = peers_common.read_png(os.path.join(folder, f"{r}-frame0.png"))
            own = peers_common.read_png(os.path.join(folder, f"{r}-reference.png"))
            cross = None
            if "slicer" in self.renderers:
                cross = peers_common.psnr(image, peers_common.read_png(os.path.join(folder, "slicer-reference.png")))
            rows.append({"volume": label, "shading": shading, "renderer": r, "node": blocks[r][0]["node"],
                         "gl_renderer": blocks[r][0]["gl_renderer"], "stats": peers_common.summarize(blocks[r]),
                         "psnr": peers_common.psnr(image, own), "psnr_vs_slicer_reference": cross,
                         "reference_ms": references[r]["frames"][0]["ms"], "blocks": blocks[r]})
        return rows

    def write(self, rows, complete):
        """results.json and table.md, after every volume and shading, so that a cut run keeps its rows."""
        a = self.a
        result = {"date": self.date, "command": shlex.join([sys.executable, *sys.argv]), "machine": machine(),
                  "load_average_before": self.load_before, "load_average_after": os.getloadavg(),
                  "seconds": time.time() - self.started, "complete": complete, "renderers": self.renderers, "rows": rows}
        with open(os.path.join(a.out, "results.json"), "w") as f:
            json.dump(result, f, indent=1)
        table = peers_common.format_table(rows) + "\n\n" + peers_common.format_side_by_side(rows)
        with open(os.path.join(a.out, "table.md"), "w") as f:
            f.write(table + "\n")
        return result, table

    def run(self):
        a = self.a
        self.display = Display(*(int(v) for v in a.size.split("x"))) if any(r in VTK_RENDERERS for r in self.renderers) else None
        self.started = time.time()
        self.date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
        self.load_before = os.getloadavg()
        rows = []
        try:
            known = volumes(a.data, a.phantom_size)
            for key in a.volume_list:
                label, volume_args, tf = known[key]
                if volume_args[0] == "--volume" and not os.path.exists(volume_args[1]):
                    print(f"run_peers: {key}: skipped, {volume_args[1]} is not there", file=sys.stderr)
                    continue
                inputs = self.export(key, volume_args, os.path.join(SOURCE, tf))
                for shading in a.shading_list:
                    rows += self.measure(key, label, inputs, shading)
                    print(peers_common.format_table(rows[-len(self.renderers):]), file=sys.stderr, flush=True)
                    self.write(rows, False)
        finally:
            if self.display:
                self.display.close()
        result, table = self.write(rows, True)
        print(f"{result['date']}  {result['machine']}\n{result['command']}\n"
              f"load average before {self.load_before[0]:.1f}, after {result['load_average_after'][0]:.1f}\n")
        print(table)
        return result


def machine():
    cpu = platform.processor() or "cpu"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def main(argv):
    return 0 if Bench(parse(argv)).run()["rows"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
