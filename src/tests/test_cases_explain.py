#!/usr/bin/python3
"""Shipped cases by name and `sph explain` through the command line (issue 16, item 6).

  test_cases_explain.py SPH CASES_DIR WORK_DIR

1. `sph cases` (the compiled-in folder, which is CASES_DIR) lists every
   CASES_DIR/*.toml by its name with its dimension and its [case] title (read
   here with Python's own TOML reader); `--markdown` gives one table row each.
2. SPH_CASES_DIR (and --cases) name another folder: a deck that does not load
   is listed with its error and the exit code is 2; `sph run NAME` and
   `sph explain NAME` find a deck there by name; a name that is none says the
   close names.
3. `sph explain`: a --set value has origin --set, an absent key "default", a
   deck value "deck line N" (its line in the file) with its SI unit and the
   value as written with its unit ("6.4 us"), a derived key "derived: ...";
   every line of a table names its key's meaning (the declaration's doc, as
   `sph keys` prints it).
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tomllib

import sph_test  # (this folder: check, fresh, finish)
from sph_test import check, failures, finish

sph, cases, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
env.pop("SPH_CASES_DIR", None)



def sph_run(*args, extra_env=None):
    p = subprocess.run([sph, *args], capture_output=True, text=True, env=dict(env, **(extra_env or {})))
    return p.returncode, p.stdout, p.stderr


# 1. Every shipped deck, by name, with its title.
code, out, err = sph_run("cases")
check(code == 0, f"sph cases exits 0 (got {code}: {err})")
decks = sorted(cases.glob("*.toml"))
check(len(decks) > 0, f"{cases} holds decks")
lines = out.splitlines()
for deck in decks:
    with open(deck, "rb") as f:
        case = tomllib.load(f).get("case", {})
    title, dim = case.get("title", ""), case.get("dimension", 2)
    row = [l for l in lines if l.split()[:1] == [deck.stem]]
    check(len(row) == 1, f"sph cases lists {deck.stem} once (got {row})")
    check(bool(row) and row[0].rstrip().endswith(title) and f" {dim}D " in row[0],
          f"sph cases: {deck.stem} with {dim}D and its title '{title}' (got {row})")
code, out, err = sph_run("cases", "--markdown")
rows = [l for l in out.splitlines() if l.startswith("| `")]
check(code == 0 and len(rows) == len(decks), f"sph cases --markdown: one row per deck (got {len(rows)}, {err})")

# 2. Another folder: a broken deck, run and explain by name, close names.
shutil.rmtree(work, ignore_errors=True)
mine = work / "my_cases"
mine.mkdir(parents=True)
shutil.copy(cases / "sod.toml", mine / "my_tube.toml")
(mine / "broken.toml").write_text("[numerics]\ncourant = -1\n")
(mine / "notes.txt").write_text("not a deck\n")
other = {"SPH_CASES_DIR": str(mine)}
code, out, err = sph_run("cases", extra_env=other)
check(code == 2, f"sph cases with a broken deck exits 2 (got {code})")
check(re.search(r"^\s*broken\s+\?\s+bad deck: .*broken\.toml.*courant", out, re.M) is not None,
      f"the broken deck is listed with its error (got {out})")
names = [l.split()[0] for l in out.splitlines() if l.startswith("  ")]
check(names == ["broken", "my_tube"], f"SPH_CASES_DIR's decks only, by name (got {names})")
code, out, err = sph_run("cases", "--cases", str(cases), extra_env=other)
check(code == 0 and "cu_al_impact" in out, f"--cases takes precedence over SPH_CASES_DIR (got {code}: {out})")
code, out, err = sph_run("run", "my_tube", "--max-steps", "2", "--no-output", "--quiet", "--out", str(work / "run"),
                         extra_env=other)
check(code == 0 and (work / "run" / "summary.json").exists(), f"sph run NAME runs the case (got {code}: {err})")
code, out, err = sph_run("run", "my_tub", extra_env=other)
check(code == 2 and "no deck 'my_tub'" in err and "close: my_tube" in err,
      f"sph run of a misspelt name exits 2 with the close name (got {code}: {err})")
code, out, err = sph_run("explain", "zzzzzzzzzzzz", extra_env=other)
check(code == 2 and "there are: broken, my_tube" in err, f"no close name: every name is listed (got {code}: {err})")
code, out, err = sph_run("explain", "my_tube.toml", extra_env=other)
check(code == 0 and out.startswith(str(mine / "my_tube.toml")), f"explain NAME.toml finds the case (got {code}: {err})")

# 3. explain: origins, units, meanings.
deck = cases / "cu_al_impact.toml"
text = deck.read_text().splitlines()
code, out, err = sph_run("explain", "cu_al_impact", "--set", "numerics.courant=0.25")
check(code == 0, f"sph explain exits 0 (got {code}: {err})")


def entry(header, key):
    """The explain line of `key` in the table headed `header`."""
    inside = False
    for l in out.splitlines():
        if not l.startswith(" "):
            inside = l == header
        elif inside and l.split()[:1] == [key]:
            return l
    return ""


line = entry("[numerics]", "courant")
check(re.search(r"= 0\.25\s+--set\s+\S", line) is not None, f"a --set value has origin --set (got '{line}')")
line = entry("[numerics]", "scheme")
check(re.search(r'= "buruchenko2002"\s+default\s+the SPH equations', line) is not None,
      f"an absent key has origin default and its meaning (got '{line}')")
end_line = next(n for n, l in enumerate(text, 1) if l.startswith("end_time"))
line = entry("[numerics]", "end_time")
check(re.search(r'= 6\.4e-06 s\s+\(as written: "6\.4 us"\)\s+deck line %d\s+\S' % end_line, line) is not None,
      f"a deck value: SI value, unit, as written, its line {end_line} (got '{line}')")
velocity_line = next(n for n, l in enumerate(text, 1) if l.startswith("velocity"))
line = entry("[[block]] 0", "velocity")
check(re.search(r'= \[0\.0, -5550\.0\] m/s\s+\(as written: \["0 km/s", "-5\.55 km/s"\]\)\s+deck line %d'
                % velocity_line, line) is not None, f"a vector with units in block 0 (got '{line}')")
line = entry("[numerics]", "kernel_symmetrisation")
check("derived: " in line, f"a derived key says its rule (got '{line}')")
line = entry("[[material]] 1", "name")
check('"aluminium"' in line, f"the second material is [[material]] 1 (got '{line}')")
keys_text = sph_run("keys")[1]
line = entry("[viscosity]", "alpha")
doc = re.search(r"^  alpha .*\n      (.*)$", keys_text, re.M).group(1)
check(line.rstrip().endswith(doc), f"explain gives the key's meaning as sph keys does ('{doc}'; got '{line}')")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
