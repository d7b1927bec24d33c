"""Small PNG figures through gnuplot (pngcairo): panels of lines, points and shapes."""
import os
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"]


@dataclass
class Line:
    x: list
    y: list             # None in y breaks the line
    title: str = ""
    color: str = PALETTE[0]
    width: float = 1.5
    style: str = "lines"  # or points


@dataclass
class Panel:
    lines: list = field(default_factory=list)
    title: str = ""
    xlabel: str = ""
    ylabel: str = ""
    logy: bool = False
    xrange: tuple | None = None
    yrange: tuple | None = None
    square: bool = False
    shapes: list = field(default_factory=list)   # gnuplot "set object ..." bodies
    ytics: list | None = None                    # [(label, position)]
    xtics: list | None = None                    # [(label, position)]
    key: str = "top right"


def quoted(text):
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'


def datablock(name, line, logy):
    rows = []
    for x, y in zip(line.x, line.y):
        if y is None or (logy and y <= 0):
            rows.append("")
        else:
            rows.append(f"{x:.6g} {y:.6g}")
    return f"${name} << EOD\n" + "\n".join(rows) + "\nEOD\n"


def panel_script(panel, index):
    s = [f"set title {quoted(panel.title)}", f"set xlabel {quoted(panel.xlabel)}",
         f"set ylabel {quoted(panel.ylabel)}", "set logscale y" if panel.logy else "unset logscale y",
         "set size ratio -1" if panel.square else "set size noratio", f"set key {panel.key} font ',8'",
         "unset object"]
    s.append(f"set xrange [{panel.xrange[0]}:{panel.xrange[1]}]" if panel.xrange else "set xrange [*:*]")
    s.append(f"set yrange [{panel.yrange[0]}:{panel.yrange[1]}]" if panel.yrange else "set yrange [*:*]")
    for axis, tics in (("x", panel.xtics), ("y", panel.ytics)):
        if tics is not None:
            s.append(f"set {axis}tics (" + ", ".join(f"{quoted(label)} {pos}" for label, pos in tics) + ")")
        else:
            s.append(f"set {axis}tics autofreq")
    for k, shape in enumerate(panel.shapes, start=1):
        s.append(f"set object {k} {shape}")
    blocks, plots = [], []
    for k, line in enumerate(panel.lines):
        name = f"p{index}l{k}"
        blocks.append(datablock(name, line, panel.logy))
        title = f"title {quoted(line.title)}" if line.title else "notitle"
        if line.style == "points":
            look = f"with points pt 7 ps {line.width} lc rgb {quoted(line.color)}"
        else:
            look = f"with lines lw {line.width} lc rgb {quoted(line.color)}"
        plots.append(f"${name} using 1:2 {look} {title}")
    if not plots:  # an empty panel still shows its frame and title
        plots.append("NaN notitle")
    return "".join(blocks) + "\n".join(s) + "\nplot " + ", ".join(plots) + "\n"


def draw(path, panels, columns=1, width=640, row_height=280):
    """Writes the panels as one PNG, atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = (len(panels) + columns - 1) // columns
    fd, temporary = tempfile.mkstemp(suffix=".png", dir=path.parent)
    os.close(fd)
    script = [f"set terminal pngcairo noenhanced size {width},{row_height * rows} font 'sans,9'",
              f"set output {quoted(temporary)}", "set grid", f"set multiplot layout {rows},{columns}"]
    script += [panel_script(p, i) for i, p in enumerate(panels)]
    script.append("unset multiplot\nset output\n")
    try:
        done = subprocess.run(["gnuplot"], input="\n".join(script), capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"gnuplot failed on {path.name}: {done.stderr.strip().splitlines()[-1:]}")
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)
