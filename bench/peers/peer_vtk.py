#!/usr/bin/python3
"""The VTK side of the peer benchmark: one block of frames of one VTK mapper, printed as JSON.

Same contract as peer_shapetf: the volume, the TF and the scene are built and one untimed warm-up
frame drawn before the timed frames; a frame is vtkRenderWindow.Render() plus reading the pixels
back (glReadPixels waits for the frame, like SoOffscreenRenderer::getBuffer()).

Inputs come from the ShapeTF side, so that both render the same numbers:
  --voxels F.raw   the voxels that ShapeTF loaded (peer_shapetf --export; F.raw.json has dims,
                   spacing, value offset and scale), placed like shapetf::volumeBox (centred on 0)
  --lut L.csv      `shapetf lut TF.iv` (index, value, r, g, b, a), entry i at value_i: the same
                   piecewise-linear table as ShapeTF's post-classification, clamped at both ends
  --changed-lut C  the TF after the benchmark's edit, for --tf-change
Camera: ShapeTF's orbit camera (render/OrbitCamera.cpp) rebuilt with VTK's camera calls.
Needs an X display (Debian's VTK 9.1 has GLX only): run_peers.py starts Xvfb for it.
"""

import argparse
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peers_common  # noqa: E402

RENDERERS = ("vtk-gpu", "vtk-cpu")


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--voxels", required=True)
    p.add_argument("--lut", required=True)
    p.add_argument("--changed-lut")
    p.add_argument("--renderer", choices=RENDERERS, default="vtk-gpu")
    p.add_argument("--size", default="512x512")
    p.add_argument("--sample-distance", type=float, default=1.0, help="voxels of the smallest spacing")
    p.add_argument("--azimuth", type=float, default=20.0)
    p.add_argument("--azimuth-step", type=float, default=2.0)
    p.add_argument("--elevation", type=float, default=15.0)
    p.add_argument("--first-frame", type=int, default=0)
    p.add_argument("--frames", type=int, default=20)
    p.add_argument("--shading", action="store_true")
    p.add_argument("--tf-change", action="store_true")
    p.add_argument("--png")
    a = p.parse_args(argv)
    try:
        w, h = (int(v) for v in a.size.split("x"))
        if w < 1 or h < 1:
            raise ValueError
    except ValueError:
        p.error(f"--size {a.size!r} is not WxH")
    a.width, a.height = w, h
    if not (0.01 <= a.sample_distance <= 16):
        p.error(f"--sample-distance {a.sample_distance} is not in [0.01, 16]")
    if a.frames < 1:
        p.error("--frames must be at least 1")
    if a.tf_change and not a.changed_lut:
        p.error("--tf-change needs --changed-lut")
    return a


def load_voxels(path):
    with open(path + ".json") as f:
        header = json.load(f)
    dims, spacing = header["dims"], header["spacing"]
    data = np.fromfile(path, dtype="<u2")
    if data.size != dims[0] * dims[1] * dims[2]:
        raise SystemExit(f"peer_vtk: {path} holds {data.size} voxels, its header says {dims}")
    # ShapeTF keeps 8-bit data in an 8-bit texture; give VTK the same type.
    if header["storedMax"] < 256:
        data = data.astype(np.uint8)
    return header, data


def orbit_direction(azimuth, elevation):
    az, el = math.radians(azimuth), math.radians(elevation)
    d = np.array([math.sin(az) * math.cos(el), math.cos(az) * math.cos(el), -math.sin(el)])
    return d / np.linalg.norm(d)


class Scene:
    def __init__(self, vtk, a, header, data):
        self.vtk, self.a, self.header = vtk, a, header
        dims = header["dims"]
        spacing = np.array(header["spacing"], np.float64)
        self.voxel = float(spacing.min())
        size = np.array(dims, np.float64) * spacing
        self.diagonal = float(np.linalg.norm(size))
        from vtkmodules.util import numpy_support

        image = vtk.vtkImageData()
        image.SetDimensions(*dims)
        image.SetSpacing(*spacing)
        # shapetf::volumeBox: the box dims * spacing centred on 0, voxel centres half a voxel inside.
        image.SetOrigin(*(-size / 2 + spacing / 2))
        self.scalars = numpy_support.numpy_to_vtk(data, deep=True)
        image.GetPointData().SetScalars(self.scalars)
        self.image = image

        self.color = vtk.vtkColorTransferFunction()
        self.opacity = vtk.vtkPiecewiseFunction()
        prop = vtk.vtkVolumeProperty()
        prop.SetColor(self.color)
        prop.SetScalarOpacity(self.opacity)
        prop.SetInterpolationTypeToLinear()
        prop.IndependentComponentsOn()
        # A LUT opacity is that of a layer one voxel (the smallest spacing) thick, as in ShapeTF.
        prop.SetScalarOpacityUnitDistance(self.voxel)
        if a.shading:
            # ShapeTF: c (0.3 + 0.7 |n.l|) + 0.25 |n.l|^16 with a headlight.
            prop.ShadeOn()
            prop.SetAmbient(0.3)
            prop.SetDiffuse(0.7)
            prop.SetSpecular(0.25)
            prop.SetSpecularPower(16.0)
        else:
            prop.ShadeOff()

        if a.renderer == "vtk-gpu":
            mapper = vtk.vtkGPUVolumeRayCastMapper()
            mapper.SetUseJittering(0)
        else:
            mapper = vtk.vtkFixedPointVolumeRayCastMapper()
            mapper.SetImageSampleDistance(1.0)
        mapper.SetInputData(image)
        mapper.SetBlendModeToComposite()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetLockSampleDistanceToInputSpacing(0)
        mapper.SetSampleDistance(a.sample_distance * self.voxel)
        self.mapper = mapper
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)

        renderer = vtk.vtkRenderer()
        renderer.SetBackground(0, 0, 0)
        renderer.AddVolume(volume)
        window = vtk.vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetMultiSamples(0)
        window.SetSize(a.width, a.height)
        window.AddRenderer(renderer)
        self.renderer, self.window = renderer, window
        self.camera = renderer.GetActiveCamera()
        self.camera.ParallelProjectionOn()
        self.pixels = vtk.vtkUnsignedCharArray()

    def set_lut(self, lut):
        values, rgb, alpha = lut
        offset, scale = self.header["valueOffset"], self.header["valueScale"]
        first, last = (values[0] - offset) / scale, (values[-1] - offset) / scale
        self.color.BuildFunctionFromTable(first, last, len(values), np.ascontiguousarray(rgb.reshape(-1)))
        self.opacity.BuildFunctionFromTable(first, last, len(values), np.ascontiguousarray(alpha))

    def set_view(self, azimuth, elevation):
        # render/OrbitCamera.cpp: eye 2 diagonals back, +z up unless looking along z, height = diagonal.
        d = orbit_direction(azimuth, elevation)
        eye = -d * 2.0 * self.diagonal
        up = (0.0, 0.0, 1.0)
        if abs(d[2]) > 0.999:
            az = math.radians(azimuth)
            up = (math.sin(az), math.cos(az), 0.0)
        c = self.camera
        c.SetFocalPoint(0.0, 0.0, 0.0)
        c.SetPosition(*eye)
        c.SetViewUp(*up)
        c.OrthogonalizeViewUp()
        c.SetParallelScale(self.diagonal / 2.0)
        c.SetClippingRange(self.diagonal, 3.0 * self.diagonal)

    def frame(self):
        """Render and read back; returns the bytes, rows bottom to top, RGB."""
        self.window.Render()
        self.window.GetPixelData(0, 0, self.a.width - 1, self.a.height - 1, 0, self.pixels, 0)
        return self.pixels

    def image_array(self):
        from vtkmodules.util import numpy_support

        rgb = numpy_support.vtk_to_numpy(self.pixels).reshape(self.a.height, self.a.width, 3)
        return rgb[::-1].copy()

    def samples(self, azimuth, elevation):
        d = np.abs(orbit_direction(azimuth, elevation))
        size = np.array(self.header["dims"], np.float64) * np.array(self.header["spacing"], np.float64)
        return max(1, int(round(float(d @ size) / (self.a.sample_distance * self.voxel))))

    def gl_renderer(self):
        for line in self.window.ReportCapabilities().splitlines():
            if "renderer string" in line:
                return line.split(":", 1)[1].strip()
        return "unknown"


def main(argv):
    a = parse(argv)
    import vtk

    t0 = time.perf_counter()
    header, data = load_voxels(a.voxels)
    lut = peers_common.read_lut_csv(a.lut)
    changed = peers_common.read_lut_csv(a.changed_lut) if a.tf_change else None
    scene = Scene(vtk, a, header, data)
    scene.set_lut(lut)
    load_ms = (time.perf_counter() - t0) * 1000.0

    angle = lambda i: a.azimuth + a.azimuth_step * i  # noqa: E731
    scene.set_view(angle(a.first_frame), a.elevation)
    w0 = time.perf_counter()
    scene.frame()
    warmup_ms = (time.perf_counter() - w0) * 1000.0

    frames, first = [], None
    for i in range(a.first_frame, a.first_frame + a.frames):
        scene.set_view(angle(i), a.elevation)
        t = time.perf_counter()
        scene.frame()
        frames.append({"index": i, "azimuth": angle(i), "elevation": a.elevation, "ms": (time.perf_counter() - t) * 1000.0,
                       "samples": scene.samples(angle(i), a.elevation)})
        if first is None:
            first = scene.image_array()
    tf_change_ms = tf_changed_frame_ms = None
    if changed is not None:
        t = time.perf_counter()
        scene.set_lut(changed)
        scene.frame()
        tf_change_ms = (time.perf_counter() - t) * 1000.0
        # The same frame again: what a frame of the changed TF costs, the change's yardstick.
        t = time.perf_counter()
        scene.frame()
        tf_changed_frame_ms = (time.perf_counter() - t) * 1000.0
    if a.png:
        peers_common.write_png(a.png, first)
    mapper = scene.mapper.GetClassName()
    out = {"side": "vtk", "renderer": a.renderer, "node": mapper, "gl_renderer": scene.gl_renderer(),
           "vtk_version": vtk.vtkVersion.GetVTKVersion(), "width": a.width, "height": a.height, "shading": a.shading,
           "sample_distance_voxels": a.sample_distance,
           "volume": {"dims": header["dims"], "spacing": header["spacing"]}, "load_ms": load_ms, "warmup_ms": warmup_ms,
           "frames": frames, "tf_change_ms": tf_change_ms, "tf_changed_frame_ms": tf_changed_frame_ms, "png": a.png}
    if a.renderer == "vtk-cpu":
        out["threads"] = scene.mapper.GetNumberOfThreads()
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
