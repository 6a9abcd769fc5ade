#!/usr/bin/env python3
"""Compares two pipeline dumps (gaitapp_bench --pipeline REPS DUMP): for each matrix, the
largest absolute difference and the largest difference relative to the matrix's largest
magnitude. Usage: compare_pipeline_dump.py BEFORE AFTER"""
import sys


def read(path):
    out, lines = {}, open(path).read().split("\n")
    i = 0
    while i < len(lines) and lines[i]:
        name, rows, cols = lines[i].split()
        rows, cols = int(rows), int(cols)
        out[name] = [[float(x) for x in lines[i + 1 + r].split()] for r in range(rows)]
        i += 1 + rows
    return out


def main():
    a, b = read(sys.argv[1]), read(sys.argv[2])
    worst = 0.0
    for name in a:
        x, y = a[name], b[name]
        scale = max((abs(v) for row in x for v in row), default=0.0) or 1.0
        diff = max((abs(p - q) for rx, ry in zip(x, y) for p, q in zip(rx, ry)), default=0.0)
        worst = max(worst, diff / scale)
        print(f"{name:12s} max |diff| {diff:10.3e}   relative to max |value| {diff / scale:10.3e}")
    print(f"worst relative {worst:.3e}")


if __name__ == "__main__":
    main()
