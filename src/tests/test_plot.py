#!/usr/bin/python3
"""`sph plot`: pictures of a run folder (issue 16, item 4).

  test_plot.py SPH CASES_DIR WORK_DIR

1. A short 2D Cu/Al run (80 cycles, snapshots every 0.05 us; tens of particles have failed): `sph plot DIR` draws the last
   snapshot for material, density, pressure and velocity; each PNG is a PNG of the figure's
   size, not blank; a field's colour bar is there (its pixels change along it and are a
   colour scale); the material picture has no colour bar, two particle colours and the
   legend "copper; aluminium" (the names of resolved.toml, in the PNG's text chunk).
2. --time "0.05 us" takes the nearest snapshot and says which; --field velocity_y, a component.
3. A short Sod run (1D, 30 cycles): density against x; --all draws every snapshot.
4. A 3D cube: the projection with its note.
5. history.csv (a fixture with impact columns and nan): history.png with the grouped panels;
   a run folder with history.csv and no series draws only it.
6. Exit 2: no such folder, an unknown field (the message lists the fields), a bad time, a
   folder that is no run; --field on a folder without snapshots. Exit 1: a snapshot the
   series lists that cannot be read (named).
"""
import os
import pathlib
import shutil
import struct
import subprocess
import sys
import zlib

import matplotlib.image
import numpy as np

import sph_test  # (this folder: check, fresh, finish)
from sph_test import check, failures, finish

sph, cases, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
fixture = pathlib.Path(__file__).with_name("plot_history_fixture.csv")
env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")



def fresh(name):
    return sph_test.fresh(work, name)


def sph_run(*args):
    r = subprocess.run([sph, *map(str, args)], env=env, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def png_text(path):
    """The tEXt and iTXt chunks of a PNG, as a dict; None if it is not a PNG."""
    data = path.read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    out, at = {}, 8
    while at + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            out[key.decode("latin-1")] = value.decode("latin-1")
        elif kind == b"iTXt":
            key, _, rest = body.partition(b"\0")
            compressed, rest = rest[0], rest[2:]
            _, _, rest = rest.partition(b"\0")  # language
            _, _, text = rest.partition(b"\0")  # translated key
            out[key.decode("utf-8")] = (zlib.decompress(text) if compressed else text).decode("utf-8")
        at += 12 + length
    return out


PICTURE_2D = (1200, (300, 1200))  # 8 in at 150 dpi, as tall as the particles' box needs (2 to 8 in)


def picture(path, size):
    """Checks a PNG of `size` (width, height or (lowest, highest)) that is not blank; returns
    (pixels, text chunks)."""
    check(path.is_file(), f"{path} written")
    if not path.is_file():
        return None, {}
    text = png_text(path)
    check(text is not None, f"{path} is a PNG")
    pixels = matplotlib.image.imread(path)[:, :, :3]
    width, height = size
    lowest, highest = height if isinstance(height, tuple) else (height, height)
    check(pixels.shape[1] == width and lowest <= pixels.shape[0] <= highest,
          f"{path}: {pixels.shape[1]}x{pixels.shape[0]}, want {size}")
    check(pixels.std() > 0.05, f"{path} is not blank (pixel std {pixels.std():.3f})")
    return pixels, text or {}


def coloured(pixels):
    """Pixels that are neither white, grey nor black (saturation above 0.2)."""
    return pixels.max(axis=2) - pixels.min(axis=2) > 0.2


def colour_bar(path, pixels, text):
    """The colour bar the PNG names is drawn: along it the colour changes through many steps,
    across it stays the same."""
    box = text.get("sph:colorbar")
    check(box is not None, f"{path} names its colour bar")
    if box is None:
        return
    x0, y0, x1, y1 = map(int, box.split())
    check(x1 - x0 > 20 and y1 - y0 > 50, f"{path}: a colour bar box {box}")
    strip = pixels[y0 + 3:y1 - 3, (x0 + x1) // 2]
    across = pixels[(y0 + y1) // 2, x0 + 3:x1 - 3]
    check(coloured(strip[None, :, :]).mean() > 0.9, f"{path}: the colour bar is coloured")
    check(len({tuple(np.round(p, 2)) for p in strip}) > 25, f"{path}: the colour bar has many colours")
    check(np.abs(strip[0] - strip[-1]).sum() > 0.5, f"{path}: its ends differ")
    check(np.abs(across - across[0]).max() < 0.05, f"{path}: it is uniform across")


# 1. Cu/Al, 2D
cu = fresh("cu_al")
code, out, err = sph_run("run", cases / "cu_al_impact.toml", "--max-steps", 80, "--threads", 2, "--quiet", "--out", cu,
                         "--set", 'output.interval="0.05 us"')
check(code == 0, f"the Cu/Al run: {code} {err}")
code, out, err = sph_run("plot", cu)
check(code == 0, f"sph plot {cu}: {code} {err}")
pngs = sorted(p.name for p in (cu / "plots").glob("cu_al_impact_*.png"))  # (and history.png, if the run wrote one)
check(len(pngs) == 4 and all(f"_{f}.png" in " ".join(pngs) for f in ("material", "density", "pressure", "velocity")),
      f"four pictures of the last snapshot: {pngs}")
last = pngs[0].rsplit("_", 1)[0] if pngs else "?"
for field in ("density", "pressure", "velocity"):
    png = cu / "plots" / f"{last}_{field}.png"
    pixels, text = picture(png, PICTURE_2D)
    if pixels is not None:
        colour_bar(png, pixels, text)
        check(text.get("sph:particles") == "16272", f"{png}: all particles drawn ({text.get('sph:particles')})")
        check(text.get("Title", "").startswith("Cu disk on Al plate at 5.55 km/s") and " \u00b5s" in text["Title"],
              f"{png}: the deck's title and t in us: {text.get('Title')}")
_, text = picture(cu / "plots" / f"{last}_density.png", PICTURE_2D)
check(text.get("sph:field") == "density [g/cm\u00b3]", f"the density's unit shown: {text.get('sph:field')}")
_, text = picture(cu / "plots" / f"{last}_pressure.png", PICTURE_2D)
check(text.get("sph:field") == "pressure [GPa]", f"the pressure in GPa: {text.get('sph:field')}")
_, text = picture(cu / "plots" / f"{last}_velocity.png", PICTURE_2D)
check(text.get("sph:field") == "|velocity| [km/s]", f"|v| in km/s: {text.get('sph:field')}")
pixels, text = picture(cu / "plots" / f"{last}_material.png", PICTURE_2D)
check(text.get("sph:legend") == "copper; aluminium", f"the material legend by name: {text.get('sph:legend')}")
check("sph:colorbar" not in text, "no colour bar for the materials")
check(int(text.get("sph:failed", "0")) > 0, f"failed particles (80 cycles: tens) drawn as such: {text.get('sph:failed')}")
if pixels is not None:
    hues = {tuple(np.round(p, 1)) for p in pixels[coloured(pixels)]}
    check(len(hues) >= 2, f"two material colours drawn: {len(hues)}")

# 2. --time, a component
code, out, err = sph_run("plot", cu, "--time", "0.05 us", "--field", "velocity_y", "--out", cu / "at")
check(code == 0, f"--time: {code} {err}")
check("the nearest snapshot is cu_al_impact_000001.vtu at t = 0.05" in out, f"--time says which snapshot: {out}")
pixels, text = picture(cu / "at" / "cu_al_impact_000001_velocity_y.png", PICTURE_2D)
check(text.get("sph:snapshot") == "cu_al_impact_000001.vtu", f"the snapshot taken: {text.get('sph:snapshot')}")
check(text.get("sph:field") == "velocity_y [km/s]", f"a component: {text.get('sph:field')}")
code, out, err = sph_run("plot", cu, "--list")
check(code == 0 and "velocity_x" in out and "material" in out and "cu_al_impact_000000.vtu" in out,
      f"--list: {out} {err}")

# 3. Sod, 1D
sod = fresh("sod")
code, out, err = sph_run("run", cases / "sod.toml", "--max-steps", 30, "--quiet", "--out", sod,
                         "--set", "output.interval=0.004")
check(code == 0, f"the Sod run: {code} {err}")
code, out, err = sph_run("plot", sod, "--field", "density,pressure", "--all")
check(code == 0, f"sph plot --all: {code} {err}")
snapshots = sorted(sod.glob("sod_*.vtu"))
drawn = sorted((sod / "plots").glob("*_density.png"))
check(len(snapshots) >= 2 and len(drawn) == len(snapshots), f"--all: {len(drawn)} of {len(snapshots)} snapshots")
for png in drawn[-1:]:
    pixels, text = picture(png, (1200, 900))
    check("sph:colorbar" not in text, "1D: the value on the y axis, no colour bar")
    check(text.get("sph:particles") == "720", f"1D: all particles ({text.get('sph:particles')})")

# 4. 3D
cube = fresh("cube")
cube.mkdir(parents=True)
(cube / "cube.toml").write_text("""[case]
title = "3D gas cube"
dimension = 3
[numerics]
end_time = 0.002
[output]
interval = 0.001
[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
[[block]]
material = "gas"
lower = [0.0, 0.0, 0.0]
count = [8, 8, 8]
spacing = 0.1
smoothing_length = 0.2
density = 1.0
specific_internal_energy = "r < 0.4 ? 10 : 1"
""")
code, out, err = sph_run("run", cube / "cube.toml", "--max-steps", 5, "--quiet", "--out", cube / "run")
check(code == 0, f"the 3D run: {code} {err}")
code, out, err = sph_run("plot", cube / "run", "--field", "specific_internal_energy")
check(code == 0, f"sph plot 3D: {code} {err}")
cube_pngs = list((cube / "run" / "plots").glob("cube_*.png"))
check(len(cube_pngs) == 1, f"one 3D picture: {cube_pngs}")
for png in cube_pngs:
    pixels, text = picture(png, PICTURE_2D)
    colour_bar(png, pixels, text)
    check(text.get("sph:particles") == "512", f"3D: every particle projected ({text.get('sph:particles')})")
    check(text.get("sph:note", "").startswith("projection along z"), f"3D: the note ({text.get('sph:note')})")

# 5. history.csv
hist = fresh("history")
hist.mkdir(parents=True)
shutil.copy(fixture, hist / "history.csv")
code, out, err = sph_run("plot", hist)
check(code == 0, f"history only: {code} {err}")
pixels, text = picture(hist / "plots" / "history.png", (1210, 1716))
check(text.get("Title") == "Cu disk on Al plate at 5.55 km/s, 16 272 particles", f"the deck's title: {text.get('Title')}")
panels = text.get("sph:panels", "").split("; ")
for panel in ("energies", "drifts (relative to the start)", "maximum density", "maximum pressure",
              "smoothing length range", "failed particles", "debris cloud and hole", "debris front velocity",
              "mass", "momentum"):
    check(panel in panels, f"history panel '{panel}' in {panels}")
shutil.copy(fixture, cu / "history.csv")
code, out, err = sph_run("plot", cu, "--field", "density", "--out", cu / "with_history")
check(code == 0 and (cu / "with_history" / "history.png").is_file(), f"a run with history.csv: {code} {err}")

# 6. bad input: exit 2
for args, says in ((["plot", work / "no_such_run"], "no such run folder"),
                   (["plot", cu, "--field", "densty"], "its fields: "),
                   (["plot", cu, "--time", "fast"], "--time"),
                   (["plot", cu, "--time", "3 km"], "not a time unit"),
                   (["plot", cases], "no .pvd series and no history.csv"),
                   (["plot", hist, "--field", "density"], "no .pvd series")):
    code, out, err = sph_run(*args)
    check(code == 2 and says in err, f"{' '.join(map(str, args))}: exit {code}, {err.strip()}")
code, out, err = sph_run("plot", cu, "--field", "densty")
check("density" in err and "velocity_x" in err and "material" in err, f"the fields listed: {err}")
# a snapshot the series lists but that cannot be read: exit 1, naming it
broken = fresh("broken")
shutil.copytree(sod, broken, ignore=shutil.ignore_patterns("plots"))
last_vtu = sorted(broken.glob("sod_*.vtu"))[-1]
last_vtu.write_bytes(b"not a vtu")
code, out, err = sph_run("plot", broken, "--field", "density")
check(code == 1 and last_vtu.name in err, f"an unreadable snapshot: exit {code}, {err.strip()}")

finish("test_plot")
