#!/usr/bin/python3
"""The instruction mix of a function's loops, from its disassembly (static counts).

  perf/loop_mix.py BINARY 'run_rows<2, sph::physics::CubicSpline<2>, sph::physics::(anonymous namespace)::PressurePass<2'

Finds the function whose demangled name contains the pattern (nm -C), disassembles it
(objdump), and for each backward branch prints the instructions between its target and it,
by class: FP arithmetic (with a memory operand or not), divisions, square roots, shuffles,
loads, stores, moves, integer/mask, branches and the rest. The counts are of the code, not of
what runs (branches inside a loop are counted whole): the VM has no hardware counters
(perf/README.md, "The pair loop against the machine").
"""
import re
import subprocess
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, pattern = sys.argv[1:]
    symbols = subprocess.run(["nm", "-C", "-S", binary], capture_output=True, text=True, check=True).stdout
    found = [line for line in symbols.splitlines() if pattern in line and " t " in line.lower()]
    if not found:
        sys.exit(f"loop_mix: no function matching {pattern!r} in {binary}")
    start, size = (int(v, 16) for v in found[0].split()[:2])
    listing = subprocess.run(["objdump", "-d", "--no-show-raw-insn", f"--start-address={start}",
                              f"--stop-address={start + size}", binary], capture_output=True, text=True,
                             check=True).stdout
    code = []
    for line in listing.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s+(\S+)\s*(.*)", line)
        if m:
            code.append((int(m.group(1), 16), m.group(2), m.group(3)))
    loops = set()
    for address, op, args in code:
        m = re.match(r"([0-9a-f]+)", args)
        if op.startswith("j") and m and start <= int(m.group(1), 16) <= address:
            loops.add((int(m.group(1), 16), address))
    for first, last in sorted(loops):
        counts = {}
        body = [(op, args) for address, op, args in code if first <= address <= last]
        for op, args in body:
            kind = classify(op, args)
            counts[kind] = counts.get(kind, 0) + 1
        print(f"loop {first:x}-{last:x}: {len(body)} instructions", dict(sorted(counts.items())))


def classify(op, args):
    memory = "(" in args
    if op.startswith("vdiv"):
        return "div"
    if op.startswith("vsqrt"):
        return "sqrt"
    if re.match(r"v(perm|shuf|unpck|insert|extract|broadcast|compress|expand|align|pshuf|blend|movddup|movhp|movlp|"
                r"pextr|pinsr)", op):
        return "shuffle+load" if memory else "shuffle"
    if re.match(r"v(fn?m(add|sub)|add|sub|mul|max|min|cmp|and|or|xor|rcp|rsqrt|round|cvt)", op) and \
            not op.startswith("vpadd"):
        return "fp+load" if memory else "fp"
    if op.startswith(("vmov", "mov")):
        if memory and "(" in args.split(",")[0]:
            return "load"
        return "store" if memory else "move"
    if op.startswith(("vp", "k")):
        return "int/mask"
    if op.startswith("j") or op in ("cmp", "test"):
        return "branch/cmp"
    return "other"


if __name__ == "__main__":
    main()
