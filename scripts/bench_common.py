"""What the benchmark scripts share: the scene list, Mitsuba and caustic renders, reference lookup."""
import json, os, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from imgcompare import np, mi  # noqa: E402

BIN = os.path.join(ROOT, "target", "release", "caustic")
REF_DIR = os.path.join(ROOT, "bench", "references")

# name: (scene file, caustic region (x0, y0, x1, y1) in pixels of the 256x192 image, or None).
# The region is the floor under the glass sphere, where its caustic lands.
SCENES = {
    "cornell_diffuse": ("scenes/cornell_diffuse.xml", None),
    "cornell_glass": ("scenes/cornell_mitsuba.xml", (150, 166, 174, 180)),
    "cubes": ("scenes/cornell_cubes.xml", None),
    "suzanne": ("scenes/cornell_suzanne.xml", None),
    "bunny": ("scenes/cornell_bunny.xml", None),
    "dragon": ("scenes/cornell_dragon.xml", None),
    "glass_bunny": ("scenes/glass_bunny.xml", None),
}


def region_rmse(img, ref, region, region_ref=None):
    """RMSE over the pixels `region` = (x0, y0, x1, y1), or None without a region; against `region_ref`
    (the region alone, see `region_reference`) when given, else against that part of `ref`."""
    if region is None:
        return None
    x0, y0, x1, y1 = region
    target = ref[y0:y1, x0:x1] if region_ref is None else region_ref
    if target.shape != img[y0:y1, x0:x1].shape:
        raise ValueError(f"the region reference is {target.shape[1]}x{target.shape[0]} pixels, the region "
                         f"{x1 - x0}x{y1 - y0}: make it again with scripts/bench-references --region")
    return float(np.sqrt(((img[y0:y1, x0:x1] - target) ** 2).mean()))


def scene_path(name):
    """The file of a benchmark scene, or of scenes/NAME.xml for one outside the Mitsuba comparison."""
    return os.path.join(ROOT, SCENES[name][0] if name in SCENES else os.path.join("scenes", f"{name}.xml"))


def mitsuba_params(name, spp, sampler):
    text = open(scene_path(name)).read()
    params = {"spp": spp, "sampler": sampler}
    if '"$integrator"' in text:
        params["integrator"] = "path"
    return params


def mitsuba_load(variant, name, spp, sampler="independent"):
    mi.set_variant(variant)
    return mi.load_file(scene_path(name), **mitsuba_params(name, spp, sampler))


def mitsuba_render(scene, spp, seed):
    """Renders an already loaded scene; returns (image, seconds). `np.array` waits for the result."""
    t0 = time.perf_counter()
    img = np.array(mi.render(scene, seed=seed, spp=spp))[..., :3].astype(np.float64)
    return img, time.perf_counter() - t0


def caustic_render(name, integrator, spp, seed, out, stats, sampler="independent", extra=()):
    cmd = [BIN, "render", scene_path(name), "-o", out, "--integrator", integrator, "--spp", str(spp),
           "--seed", str(seed), "--sampler", sampler, "--quiet", "--stats-json", stats, *extra]
    t0 = time.perf_counter()
    subprocess.check_call(cmd)
    wall = time.perf_counter() - t0
    return cmd, wall, json.load(open(stats))


def write_exr(path, img):
    """Writes an RGB image as a half-float EXR."""
    bmp = mi.Bitmap(img.astype(np.float32), mi.Bitmap.PixelFormat.RGB)
    bmp.convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.Float16, False).write(path)


def write_png(path, img):
    """Writes an RGB image as an 8-bit sRGB PNG, for looking at."""
    bmp = mi.Bitmap(img.astype(np.float32), mi.Bitmap.PixelFormat.RGB)
    bmp.convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.UInt8, True).write(path)


def reference(name):
    """The stored converged reference of `name` (Mitsuba's path tracer), and its path."""
    from imgcompare import read_exr
    path = os.path.join(REF_DIR, f"{name}.mitsuba.exr")
    return read_exr(path), os.path.relpath(path, ROOT)


def region_reference(name):
    """The caustic region's own converged reference (`scripts/bench-references --region`) and its path, or
    (None, None)."""
    from imgcompare import read_exr
    path = os.path.join(REF_DIR, f"{name}.region.mitsuba.exr")
    return (read_exr(path), os.path.relpath(path, ROOT)) if os.path.exists(path) else (None, None)
