#!/usr/bin/python3
"""Signals and restart through the command line (issue 14, items 1 and 2).

  test_interrupt.py SPH CASES_DIR WORK_DIR

1. SIGINT, SIGTERM and SIGHUP during a run: the run finishes its cycle, writes
   a checkpoint, a last snapshot and summary.json ("interrupted: SIG..."),
   says how to restart, and exits 130, 143, 129; the .pvd lists only files
   that exist and parse, and no temporary is left. `sph restart` then goes on.
2. A second signal stops at once (killed by the signal).
3. 100 cycles, then `sph restart` to 200, give snapshots bitwise identical to
   200 cycles straight (across thread counts: 1 then 2 against 2).
4. A damaged or missing checkpoint is refused (exit 2).
5. A non-physical state (Sod at 4e5 times the pressure ratio, no viscosity:
   the ideal gas's e < 0 at cycle 1770) stops the run with exit 3 naming the
   step, particle and field, and the last good state (cycle 1769) is the last
   snapshot and the checkpoint; a restart from it meets the same state; an
   energy floor (material.energy_floor) takes the run past it, counted.
DIR/history.csv (a row every 10 cycles): a signal's stop keeps the rows to the
stop, the restart goes on from there, a restarted run's file is the straight
run's byte for byte, and a stop on a non-physical state ends it at the last
row before the bad cycle.
"""
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import json
import xml.etree.ElementTree as ET

import sph_test  # (this folder: check, fresh, finish)
from sph_test import check, failures, finish

sph, cases, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")



def fresh(name):
    return sph_test.fresh(work, name)


def series(d, stem):
    """(time, file) of the .pvd; each file exists and is an XML VTKFile."""
    root = ET.parse(d / (stem + ".pvd")).getroot()
    out = []
    for ds in root.iter("DataSet"):
        f = d / ds.get("file")
        check(f.is_file(), f"{f} listed in the .pvd exists")
        if f.is_file():
            check(f.read_bytes().rstrip().endswith(b"</VTKFile>"), f"{f} is a whole .vtu")
        out.append((float(ds.get("timestep")), ds.get("file")))
    return out


def state(vtu):
    """A snapshot's points and point arrays: its bytes from <Piece on (the field data
    before it holds the provenance: start time, threads)."""
    data = vtu.read_bytes()
    at = data.find(b"<Piece")
    return data[at:] if at >= 0 else b""


def history_cycles(d):
    """The cycle column of DIR/history.csv."""
    lines = (d / "history.csv").read_text().splitlines()
    rows = [l for l in lines if not l.startswith("#")][1:]  # after the column names
    return [int(l.split(",")[0]) for l in rows]


def start_and_signal(d, sigs, after_step):
    """Run Cu/Al on 2 threads; once it prints `step after_step`, send sigs."""
    p = subprocess.Popen([sph, "run", str(cases / "cu_al_impact.toml"), "--threads", "2", "--out", str(d),
                          "--progress", "10"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    for line in p.stdout:
        if line.startswith(f"step {after_step} "):
            for s in sigs:
                p.send_signal(s)
            break
    out, err = p.communicate(timeout=300)
    return p.returncode, err


# 1. each signal: a clean stop
for sig, code in ((signal.SIGINT, 130), (signal.SIGTERM, 143), (signal.SIGHUP, 129)):
    name = signal.Signals(sig).name
    d = fresh("interrupt_" + name)
    rc, err = start_and_signal(d, [sig], 30)
    check(rc == code, f"{name}: exit {code}, got {rc} ({err.strip()})")
    check(f"interrupted by {name}" in err and "sph restart" in err, f"{name}: one line says so and how to restart: {err!r}")
    summary = json.loads((d / "summary.json").read_text())
    check(summary["status"] == "interrupted: " + name, f"{name}: summary status {summary['status']!r}")
    check(summary["checkpoint"] and (d / summary["checkpoint"]).is_file(), f"{name}: the checkpoint is there")
    entries = series(d, "cu_al_impact")
    check(abs(entries[-1][0] - summary["time"]) <= 1e-15 * summary["time"], f"{name}: a last snapshot at the stop")
    check(not list(d.glob("*.tmp.*")), f"{name}: no temporary left")
    if sig == signal.SIGINT:
        stop = summary["steps"]
        r = subprocess.run([sph, "restart", str(d), "--max-steps", str(stop + 10), "--threads", "2", "-q"],
                           capture_output=True, text=True, env=env)
        check(r.returncode == 0, f"restart after {name}: exit 0, got {r.returncode} ({r.stderr.strip()})")
        after = json.loads((d / "summary.json").read_text())
        check(after["status"] == "completed" and after["steps"] == stop + 10 and after["first_step"] == stop,
              f"restart after {name}: ran cycles {stop}..{stop + 10}: {after['status']}, {after['steps']}")
        check(len(series(d, "cu_al_impact")) == len(entries) + 1, "restart: the series goes on in the same .pvd")
        check(history_cycles(d) == list(range(0, stop + 11, 10)), f"history.csv: a row every 10 cycles to {stop + 10}")

# 2. a second signal stops at once
d = fresh("interrupt_twice")
rc, err = start_and_signal(d, [signal.SIGTERM, signal.SIGINT], 30)
check(rc in (-signal.SIGINT, -signal.SIGTERM), f"a second signal kills at once: return code {rc}")
if (d / "cu_al_impact.pvd").exists():
    series(d, "cu_al_impact")

# 3. restart is bitwise the straight run (Sod: 200 cycles; 1 thread then 2, against 2)
deck = str(cases / "sod.toml")
straight, split = fresh("restart_straight"), fresh("restart_split")
run = lambda *a: subprocess.run([sph, *a, "-q"], capture_output=True, text=True, env=env)
r1 = run("run", deck, "--max-steps", "200", "--threads", "2", "--out", str(straight))
r2 = run("run", deck, "--max-steps", "100", "--threads", "1", "--checkpoint-every", "40", "--out", str(split))
r3 = run("restart", str(split), "--max-steps", "200", "--threads", "2")
check(r1.returncode == 0 and r2.returncode == 0 and r3.returncode == 0,
      f"straight/split/restart exit 0: {r1.returncode} {r2.returncode} {r3.returncode} {r3.stderr}")
a, b = dict(series(straight, "sod")), dict(series(split, "sod"))
check(len(a) >= 2, "the straight run wrote snapshots")
for t, f in a.items():
    check(t in b, f"the restarted series has t = {t!r}")
    if t in b:
        check(state(straight / f) == state(split / b[t]) != b"", f"snapshot at t = {t!r} bitwise equal")
sa, sb = (json.loads((x / "summary.json").read_text()) for x in (straight, split))
check(sa["end"] == sb["end"], f"end totals equal: {sa['end']} vs {sb['end']}")
check((straight / "history.csv").read_bytes() == (split / "history.csv").read_bytes(),
      "history.csv of the restarted run is the straight run's, byte for byte")
check(sorted(p.name for p in split.glob("*.checkpoint")) == ["sod_step0000000080.checkpoint",
                                                            "sod_step0000000100.checkpoint"],
      f"the two newest checkpoints kept: {sorted(p.name for p in split.glob('*.checkpoint'))}")

# 4. a damaged checkpoint is refused (exit 2) with the file and the fault
newest = split / "sod_step0000000100.checkpoint"
data = newest.read_bytes()
damaged = fresh("restart_damaged")
damaged.mkdir(parents=True)
(damaged / "sod_step0000000100.checkpoint").write_bytes(data[: len(data) // 2])
r = run("restart", str(damaged))
check(r.returncode == 2 and "truncated" in r.stderr, f"truncated checkpoint: exit 2, says so: {r.returncode} {r.stderr}")
flipped = bytearray(data)
flipped[len(flipped) // 3] ^= 0x40
(damaged / "sod_step0000000100.checkpoint").write_bytes(bytes(flipped))
r = run("restart", str(damaged / "sod_step0000000100.checkpoint"))
check(r.returncode == 2 and "corrupted" in r.stderr, f"flipped byte: exit 2, says so: {r.returncode} {r.stderr}")
r = run("restart", str(work / "no_such_run"))
check(r.returncode == 2, f"no checkpoint: exit 2: {r.returncode} {r.stderr}")

# 5. a non-physical state: exit 3, the last good state written
unstable = ["--set", "block.0.specific_internal_energy=1e6", "--set", "viscosity.alpha=0", "--set", "viscosity.beta=0",
            "--max-steps", "1800"]
d = fresh("negative_energy")
r = run("run", deck, *unstable, "--out", str(d))
check(r.returncode == 3, f"negative energy: exit 3, got {r.returncode} ({r.stderr.strip()})")
check("step 1770" in r.stderr and "specific_internal_energy = -" in r.stderr and "material 'gas'" in r.stderr,
      f"the message names step, material and field: {r.stderr!r}")
summary = json.loads((d / "summary.json").read_text())
check(summary["steps"] == 1769 and summary["status"].startswith("failed: "), f"summary at the last good state: "
      f"{summary['steps']} {summary['status'][:40]}")
check(summary["checkpoint"] == "sod_step0000001769.checkpoint", f"checkpoint of the last good state: {summary['checkpoint']}")
check(series(d, "sod")[-1][0] == summary["time"], "the last snapshot is the last good state")
check(history_cycles(d)[-1] == 1760, f"history.csv ends at the last row before the bad cycle: {history_cycles(d)[-1]}")
r = run("restart", str(d))
check(r.returncode == 3 and "step 1770" in r.stderr, f"a restart meets the same state: {r.returncode} {r.stderr!r}")
d = fresh("negative_energy_floor")
r = run("run", deck, *unstable, "--set", "material.0.energy_floor=0", "--out", str(d))
summary = json.loads((d / "summary.json").read_text())
check(summary["steps"] > 1770 and summary["floored_values"] > 0,
      f"a floor goes past it: {summary['steps']} cycles, {summary['floored_values']} values raised")

finish("test_interrupt")
