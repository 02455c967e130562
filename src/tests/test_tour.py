"""Runs every command of README.md's 5-minute tour (the lines of the shell
block between <!-- BEGIN TOUR --> and <!-- END TOUR -->), as a newcomer would
after the two set-up commands, in a scratch folder:
  build/bin/sph ...          the build's sph (the binary this test is given);
  paraview --script=F.py     F.py under the stand-in for paraview.simple
                             (src/tests/fake_paraview: ParaView cannot be
                             installed beside libvtk9-dev here);
  pvpython F.py [PNG]        the same;
  # ...                      a comment.
Any other command fails the test (the tour must stay runnable). Each command
must exit 0; what each one promises is checked after it.

usage: test_tour.py SPH README WORK_DIR"""
import json
import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import sph_test  # (this folder: check, fresh, finish)
from sph_test import check, failures, finish

sph, readme, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
fake = Path(__file__).resolve().parent / "fake_paraview"



text = readme.read_text()
begin, end = text.find("<!-- BEGIN TOUR -->"), text.find("<!-- END TOUR -->")
check(0 <= begin < end, "README.md has the tour between <!-- BEGIN TOUR --> and <!-- END TOUR -->")
block = text[begin:end]
commands = [line.strip() for line in block.splitlines() if line.startswith("    ") and line.strip()]
check(len(commands) >= 5, f"the tour has its commands: {commands}")

shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
env = dict(os.environ, OMP_WAIT_POLICY="passive", PYTHONPATH=str(fake), VIEW_LOG=str(work / "view_log.json"))
for command in commands:
    if command.startswith("#"):
        continue
    words = shlex.split(command.split(" #")[0])
    if words[0] == "build/bin/sph":
        argv = [sph] + words[1:]
    elif words[0] == "paraview" and len(words) == 2 and words[1].startswith("--script="):
        argv = ["/usr/bin/python3", words[1][len("--script="):]]
    elif words[0] == "pvpython":
        argv = ["/usr/bin/python3"] + words[1:]
    else:
        check(False, f"the tour's command {command!r} is one this test knows how to run")
        continue
    print("tour:", command, flush=True)
    r = subprocess.run(argv, cwd=work, capture_output=True, text=True, env=env, timeout=900)
    check(r.returncode == 0, f"{command!r} exits 0: {r.returncode} {r.stderr[-2000:]}")
    if words[0] == "build/bin/sph" and words[1] == "run":
        out = work / "out" / Path(words[2]).stem
        summary = json.loads((out / "summary.json").read_text())
        check(summary["status"] == "completed", f"{command!r}: the run completed: {summary['status']}")
        check((out / "view.py").is_file() and list(out.glob("*.pvd")), f"{command!r}: a series and view.py in {out}")
        check("cycles/s" in r.stdout and "ETA" in r.stdout, f"{command!r}: progress lines with the rate and ETA")
    if words[0] == "build/bin/sph" and words[1] == "plot":
        pictures = list((work / words[2]).glob("plots/*.png"))
        check(pictures, f"{command!r}: PNGs in {words[2]}/plots")
        for p in pictures:
            check(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f"{p} is a PNG")
    if words[0] in ("paraview", "pvpython"):
        calls = json.loads((work / "view_log.json").read_text())
        check(["ColorBy", ["POINTS", "material"]] in calls, f"{command!r}: the view is coloured by material")

print("test_tour:", "FAILED " + str(len(failures)) if failures else f"all passed ({len(commands)} commands)")
sys.exit(1 if failures else 0)
