#!/usr/bin/env python3
"""Turns CMake's graph of the targets (cmake --graphviz) into the picture of the layers in
docs/ARCHITECTURE.md: one box per layer, the CLI on top, and only the direct dependencies that
are not implied by others (graphviz's tred), so that the layering reads at a glance."""
import re
import subprocess
import sys

text = open(sys.argv[1]).read()
names = {node: label.split("\\n")[0] for node, label in re.findall(r'"(node\d+)"\s*\[\s*label\s*=\s*"([^"]*)"', text)}
edges = {(a, b) for a, b in re.findall(r'"(node\d+)"\s*->\s*"(node\d+)"', text) if a != b}  # a module target lists itself
# The umbrella target evodyn::evodyn only forwards: the CLI depends on what it links.
umbrella = [n for n, name in names.items() if name == "evodyn_all"]
for u in umbrella:
    into = [a for a, b in edges if b == u]
    out = [b for a, b in edges if a == u]
    edges = {(a, b) for a, b in edges if u not in (a, b)} | {(a, b) for a in into for b in out}
    del names[u]

def label(node):
    name = names[node]
    return "evodyn (CLI)" if name == "evodyn" else name.removeprefix("evodyn_")

lines = ["digraph layers {", "  rankdir=BT;", '  node [shape=box, style="rounded,filled", fillcolor="#eef3fb", fontname=Helvetica];']
lines += [f'  "{label(n)}";' for n in names]
lines += [f'  "{label(a)}" -> "{label(b)}";' for a, b in sorted(edges) if a in names and b in names]
lines.append("}")
reduced = subprocess.run(["tred"], input="\n".join(lines), capture_output=True, text=True, check=True).stdout
subprocess.run(["dot", "-Tpng", "-Gdpi=110", "-o", sys.argv[2]], input=reduced, text=True, check=True)
