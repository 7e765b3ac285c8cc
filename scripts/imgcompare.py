"""Helpers shared by the comparison scripts: pip installs, EXR reading, error metrics."""
import subprocess, sys


def ensure(mod, pkg):
    """Imports `mod`, installing `pkg` with pip first when it is missing."""
    try:
        __import__(mod)
    except ImportError:
        subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", pkg])


ensure("numpy", "numpy")
ensure("mitsuba", "mitsuba")
import numpy as np  # noqa: E402
import mitsuba as mi  # noqa: E402

mi.set_variant("scalar_rgb")


def read_exr(path):
    """The beauty image (root R, G, B channels) of an EXR written by caustic or Mitsuba, as float64."""
    layers = dict(mi.Bitmap(path).split())
    return np.array(layers.get("<root>", mi.Bitmap(path)))[..., :3].astype(np.float64)


def metrics(img, ref):
    """RMSE and relative MSE (mean of (img - ref)^2 / (ref^2 + 0.01)) of `img` against `ref`."""
    d2 = (img - ref) ** 2
    return float(np.sqrt(d2.mean())), float((d2 / (ref ** 2 + 1e-2)).mean())


def firefly(img, ref, fraction=1e-3):
    """The firefly metric: the mean of the largest `fraction` (0.1%) of the per-pixel errors of `img` against
    `ref` (each pixel's RMS over its channels), at least one pixel; a speckle of bright pixels raises it
    long before it moves the RMSE."""
    err = np.sqrt(((img - ref) ** 2).mean(axis=-1)).ravel()
    k = max(1, int(round(fraction * err.size)))
    return float(np.partition(err, err.size - k)[err.size - k:].mean())
