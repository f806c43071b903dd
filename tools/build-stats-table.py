#!/usr/bin/env python3
"""Turns `vkrt build-stats --json` output into Markdown tables.

Usage: tools/build-stats-table.py STATS.json [...]  > table.md
One table row per scene and builder: triangles, GPU and host build time
(median [min-max]), nodes, depth, MiB, SAH cost and ratio to the sweep SAH;
then, for the GPU builders, the median per-pass GPU times.
"""
import json
import os
import sys


def short(scene):
    return os.path.basename(scene)


def main(paths):
    records = []
    for p in paths:
        with open(p) as f:
            records.extend(json.load(f))
    print("| scene | triangles | builder | GPU ms (median [min-max]) | host ms (median [min-max]) "
          "| nodes | depth | MiB | SAH | SAH / sweep |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in records:
        gpu = (f"{r['gpu_ms']:.2f} [{r['gpu_ms_min']:.2f}-{r['gpu_ms_max']:.2f}]"
               if r["gpu_ms"] > 0 else "-")
        host = f"{r['host_ms']:.2f} [{r['host_ms_min']:.2f}-{r['host_ms_max']:.2f}]"
        print(f"| {short(r['scene'])} | {r['triangles']:,} | {r['builder']} | {gpu} | {host} "
              f"| {r['nodes']:,} | {r['depth']} | {r['bytes'] / 2**20:.2f} | {r['sah_cost']:.2f} "
              f"| {r['sah_ratio']:.3f} |")
    gpu_records = [r for r in records if r["passes"]]
    if not gpu_records:
        return
    names = []
    for r in gpu_records:
        for n in r["passes"]:
            group = n.split(".")[0] if n.startswith("sort.") else n
            if group not in names:
                names.append(group)
    print()
    print("| scene | builder | " + " | ".join(names) + " | total |")
    print("|---|---|" + "---:|" * (len(names) + 1))
    for r in gpu_records:
        grouped = {}
        for n, ms in r["passes"].items():
            group = n.split(".")[0] if n.startswith("sort.") else n
            grouped[group] = grouped.get(group, 0.0) + ms
        cells = " | ".join(f"{grouped.get(n, 0.0):.2f}" for n in names)
        print(f"| {short(r['scene'])} | {r['builder']} | {cells} | {r['gpu_ms']:.2f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
