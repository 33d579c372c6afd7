#!/usr/bin/env python3
"""The residual stress after compaction of Examples 1 and 2, deck variant by variant.

Each variant is the example's deck up to the end of its compaction (the line before GAIN) with one
change; the table gives the last row's mean stress S0 and deviatoric stress q (kPa), VMA and
coordination number. Usage: validation/residual_stress.py [ASBAL] (default build/release/asbal);
the runs go to out/residual-stress/.
"""
import csv
import os
import subprocess
import sys

asbal = sys.argv[1] if len(sys.argv) > 1 else "build/release/asbal"
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
work = os.path.join("out", "residual-stress")
os.makedirs(work, exist_ok=True)


def compaction(deck):
    lines = open(os.path.join(root, "examples", deck)).read().splitlines(keepends=True)
    end = next(i for i, l in enumerate(lines) if l.upper().startswith("GAIN"))
    return "".join(lines[:end]) + "PR G I S\nSTOP\n"


def sub(s, a, b):
    assert a in s, a
    return s.replace(a, b, 1)


def rest_tripled(s):
    lines = s.splitlines(keepends=True)
    start = next(i for i, l in enumerate(lines) if l.lower().startswith("grid 0 0 0 0 0 0"))
    block = "".join(lines[start + 1:-2])
    return "".join(lines[:-2]) + block * 2 + "".join(lines[-2:])


examples = {
    "Example 1 (150 spheres)": ("example1_150.dat", "SHE 1E8 1 1 2E6 2E5 2E4 2E2", "NO 2E8 1 1 2E6 2E5 2E4 2E2",
                                "FRIC .1 1 1 0", "FRIC 1 1 1 0"),
    "Example 2 (512 spheres)": ("example2_512.dat", "SH 1E8 1 1 2E1 2E1 2E1 2E1", "NO 2E8 1 1 2E1 2E1 2E1 2E1",
                                "FRIC 0.05 1 1 0", "FRIC 0.7 1 1 0"),
}
for title, (deck, sh, no, low, high) in examples.items():
    base = compaction(deck)
    variants = [
        ("as the deck (BINDER EXACT)", base),
        ("BINDER ASBAL1995", sub(base, "FRAC 0.05\n", "FRAC 0.05\nBINDER ASBAL1995\n")),
        ("no compaction binder", sub(sub(base, sh, sh.split(" 1 1 ")[0] + " 1 1 0 0 0 0"),
                                     no, no.split(" 1 1 ")[0] + " 1 1 0 0 0 0")),
        ("stiffness-proportional damping off", sub(base, "DAMP .5 .25 0 0", "DAMP .5 .25 0 1")),
        ("no damping", sub(base, "DAMP .5 .25 0 0", "DAMP 0 .25 1 1")),
        ("no low-friction rest", sub(base, low, high)),
        ("frictionless rest", sub(base, low, low.split(" ")[0] + " 0 1 1 0")),
        ("rest three times as long", rest_tripled(base)),
    ]
    print(f"\n{title}\n\n| variant | cycles | S0 (kPa) | q (kPa) | VMA | coordination |\n|---|---|---|---|---|---|")
    for name, text in variants:
        path = os.path.join(work, "v.dat")
        open(path, "w").write(text)
        subprocess.run([asbal, "run", path, "--quiet", "--out", work], check=True, stderr=subprocess.DEVNULL)
        r = list(csv.DictReader(open(os.path.join(work, "v.csv"))))[-1]
        print("| %s | %d | %.1f | %.1f | %.4f | %.2f |" % (name, int(r["cycle"]), float(r["s0"]) / 1e3,
                                                          float(r["q"]) / 1e3, float(r["vma"]), float(r["coord"])))
