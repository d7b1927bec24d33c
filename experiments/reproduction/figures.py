"""The paper's figures redrawn from run data: error curves, chemotaxis paths, velocities, gait diagrams."""
from .gnuplot import PALETTE, Line, Panel, draw


def fitness_figure(path, title, runs):
    """Figs. 4-8: (A) population average and (B) best so far per generation, one line per run.
    runs: [(label, log rows)]."""
    average = Panel(title=f"{title}: (A) average population performance", xlabel="generation",
                    ylabel="error (squared px)", logy=True)
    best = Panel(title=f"{title}: (B) best individual performance (so far, single draws)",
                 xlabel="generation", ylabel="error (squared px)", logy=True)
    for k, (label, rows) in enumerate(runs):
        colour = PALETTE[k % len(PALETTE)]
        generations = [r["generation"] for r in rows]
        average.lines.append(Line(generations, [r["mean"] for r in rows], label, colour))
        best.lines.append(Line(generations, [r["best_ever"] for r in rows], label, colour))
    draw(path, [average, best], columns=2, width=1000, row_height=340)


def arena_shapes(half_width, patch_radius):
    return [f"rectangle from {-half_width},{-half_width} to {half_width},{half_width} fs empty border lc rgb '#555555' lw 2",
            f"circle at 0,0 size {patch_radius} fc rgb '#2ca02c' fs transparent solid 0.5 noborder"]


def path_panel(title, trials, half_width, patch_radius, zoom=None):
    """Chemotaxis paths (a trial per line) with their starts marked; zoom: half-width of a view
    centred on the patch."""
    extent = zoom or half_width * 1.03
    panel = Panel(title=title, xlabel="x (px)", ylabel="y (px)", square=True, xrange=(-extent, extent),
                  yrange=(-extent, extent), shapes=arena_shapes(half_width, patch_radius), key="off")
    for k, t in enumerate(trials):
        panel.lines.append(Line(t["x"], t["y"], "", PALETTE[k % len(PALETTE)], 1.0))
    if zoom is None:
        panel.lines.append(Line([t["x"][0] for t in trials], [t["y"][0] for t in trials], "", "#000000", 0.8, "points"))
    return panel


def velocity_panel(title, traces):
    """Figs. 11-12: forward velocity over time. traces: [(label, trace columns)]."""
    panel = Panel(title=title, xlabel="time", ylabel="forward velocity")
    for k, (label, trace) in enumerate(traces):
        panel.lines.append(Line(trace["time"], trace["body_velocity"], label, PALETTE[k % len(PALETTE)], 1.2))
    return panel


def gait_panel(title, trace, since=0.0):
    """Fig. 13: a bar for each leg while its foot is up (swing), front legs on top."""
    legs = sorted((k[len("foot_down_"):] for k in trace if k.startswith("foot_down_")),
                  key=lambda leg: (leg[0] == "L", -int(leg[1:])))
    panel = Panel(title=title, xlabel="time", ytics=[(leg, i) for i, leg in enumerate(legs)],
                  yrange=(-0.7, len(legs) - 0.3), key="off")
    time = trace["time"]
    for i, leg in enumerate(legs):
        down = trace[f"foot_down_{leg}"]
        y = [i if (t >= since and d < 0.5) else None for t, d in zip(time, down)]
        panel.lines.append(Line(time, y, "", "#000000", 7.0))
    panel.xrange = (since, time[-1])
    return panel


def strip_panel(title, ylabel, groups, logy=False):
    """One column of points per group (label, values): each point one agent or run."""
    panel = Panel(title=title, ylabel=ylabel, logy=logy, key="off", xrange=(-0.5, len(groups) - 0.5),
                  xtics=[(label, k) for k, (label, _) in enumerate(groups)])
    for k, (_, values) in enumerate(groups):
        panel.lines.append(Line([k] * len(values), list(values), "", PALETTE[k % len(PALETTE)], 1.5, "points"))
    return panel


def save(path, panels, columns=1, width=640, row_height=280):
    draw(path, panels, columns=columns, width=width, row_height=row_height)
