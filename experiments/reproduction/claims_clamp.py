"""Section 3.2, behind Fig. 3: the modes of an evolved chemotaxis network with its sensory inputs clamped."""
import math

from . import figures
from .claims import Claim, Finding, NOT, PARTLY, REPRODUCED, table
from .claims_chemotaxis import BILATERAL, STANDARD, agents
from .gnuplot import Line, Panel

SMALL = 1e-3      # an intensity at most this is small (intermediate to large distances from the patch)
LARGE = 0.1       # at least this is large (the sensors near saturation, inside the patch)
ACTIVE = 0.9      # a motor is continuously active above this share of the window, silent below 1 - it
CLOSE = 1.25      # two small inputs this far apart differ "relatively little" (a decade is too coarse)
MODES = ("oscillating", "steady turn toward the stronger side", "straight ahead", "other", "stopped")


def decades(clamp):
    left, right = clamp["intensity"]
    return math.log10(left), math.log10(right)


def mode_of(clamp):
    """One of MODES for a clamped pair of intensities."""
    if clamp["mode"] == "oscillating":
        return MODES[0]
    if clamp["mode"] != "settled":
        return MODES[3]
    left, right = clamp["motor_left"]["active_fraction"], clamp["motor_right"]["active_fraction"]
    on = lambda share: share >= ACTIVE
    off = lambda share: share <= 1 - ACTIVE
    l_dec, r_dec = decades(clamp)
    if on(left) and on(right):
        return MODES[2]
    if off(left) and off(right):
        return MODES[4]
    # the motor opposite the stronger sensor drives, turning the agent toward it
    if (r_dec > l_dec and on(left) and off(right)) or (l_dec > r_dec and on(right) and off(left)):
        return MODES[1]
    return MODES[3]


def close_pairs(study, run):
    """Clamps at small inputs CLOSE apart, either side stronger."""
    return [study.clamp(run, a, b) for i in (SMALL / 10, SMALL) for a, b in ((i, CLOSE * i), (CLOSE * i, i))]


def regimes(sweep, close):
    """The paper's three regimes, each as (cells in the regime, cells showing its mode)."""
    cells = sweep["clamps"]
    small = [c for c in cells if max(c["intensity"]) <= SMALL * 1.0001 and c["intensity"][0] == c["intensity"][1]]
    small += close
    apart = [c for c in cells if abs(decades(c)[0] - decades(c)[1]) >= 1.9999]
    saturated = [c for c in cells if min(c["intensity"]) >= LARGE * 0.9999 and c["intensity"][0] == c["intensity"][1]]
    oscillating = [c for c in small if mode_of(c) == MODES[0]]
    unequal = [c for c in oscillating if c["intensity"][0] != c["intensity"][1]]
    biased = [c for c in unequal if (c["motor_left"]["active_fraction"] > c["motor_right"]["active_fraction"]) ==
              (c["intensity"][1] > c["intensity"][0])]
    return {"small": (small, oscillating), "biased": (unequal, biased),
            "apart": (apart, [c for c in apart if mode_of(c) == MODES[1]]),
            "saturated": (saturated, [c for c in saturated if mode_of(c) == MODES[2]]),
            "stopped": (saturated, [c for c in saturated if mode_of(c) == MODES[4]])}


def mode_panel(title, sweep):
    colours = {MODES[0]: "#d62728", MODES[1]: "#1f77b4", MODES[2]: "#2ca02c", MODES[3]: "#7f7f7f", MODES[4]: "#000000"}
    panel = Panel(title=title, xlabel="log10 intensity, left sensor", ylabel="log10 intensity, right sensor",
                          square=True, xrange=(-5.5, 0.5), yrange=(-5.5, 0.5), key="outside right top vertical")
    for mode in MODES:
        cells = [decades(c) for c in sweep["clamps"] if mode_of(c) == mode]
        if cells:
            panel.lines.append(Line([x for x, _ in cells], [y for _, y in cells], mode, colours[mode], 3.0, "points"))
    return panel


def clamped_modes(study):
    rows, full, two, best = [], [], [], None
    for r in agents(study, BILATERAL):
        sweep = study.clamp_sweep(r)
        found = regimes(sweep, close_pairs(study, r))
        shown = {"small": bool(found["small"][1]), "biased": bool(found["biased"][1]),
                 "apart": 2 * len(found["apart"][1]) > len(found["apart"][0]),
                 "saturated": len(found["saturated"][1]) == len(found["saturated"][0]) > 0}
        modes = [shown["small"] and shown["biased"], shown["apart"], shown["saturated"]]
        has_all = all(modes)
        full.append(has_all)
        two.append(sum(modes) >= 2)
        score = (has_all, sum(shown.values()), len(found["small"][1]))
        if best is None or score > best[0]:
            best = (score, r, sweep)
        rows.append((r.name, *(f"{len(hits)} of {len(cells)}" for cells, hits in found.values())))
    numbers = table(["agent", f"small, nearly equal inputs (equal, or {CLOSE:g} apart; at most {SMALL:g}): oscillating",
                     "of those unequal: the longer burst opposite the stronger side",
                     "inputs two or more decades apart: steady turn toward the stronger side",
                     f"large equal inputs (>= {LARGE:g}): straight ahead", "the same: both motors silent (a stop)"],
                    rows)
    numbers += ["", f"{sum(full)} of {len(full)} agents show all three modes; {sum(two)} show at least two."]
    _, r, sweep = best
    figures.save(study.figure("fig3_clamped_modes.png"),
                 [mode_panel(f"{r.name}: modes with sensors clamped", sweep)], width=760, row_height=460)
    verdict = REPRODUCED if any(full) else PARTLY if any(two) else NOT
    why = {REPRODUCED: "some agent oscillates with a bias under small, nearly equal inputs, turns steadily when they "
                       "differ widely and runs straight when both are large",
           PARTLY: "some agent shows two of the three modes, none all three",
           NOT: "no agent shows more than one of the three modes"}[verdict]
    why += f" ({sum(full)} and {sum(two)} of {len(full)} agents show all three and at least two)"
    return Finding(verdict, why + ".", numbers, ["fig3_clamped_modes.png"])


CLAIMS = [
    Claim("With its sensors clamped, a klinotactic network oscillates, turns steadily or runs straight (Fig. 3)",
          "3 Chemotaxis", "we clamped the sensory inputs to different values and examined the resulting network "
          "dynamics. When the sensory input signals were small in absolute magnitude and their difference was also "
          "relatively small ... the network generated an oscillatory output in which the duration of the output burst "
          "on the side opposite the stronger signal was somewhat longer ... When the relative difference between the "
          "two sensory inputs was large ... the motor output on the side opposite the stronger signal was "
          "continuously active ... when the absolute magnitudes of the sensory inputs were large but their difference "
          "was zero ... both motor outputs were continuously active",
          f"Each bilateral agent's network is clamped at every pair of intensities 1e-5 .. 1, a decade apart "
          f"(`evodyn analyze clamp --sweep`), and at small pairs {CLOSE:g} apart (1e-4 and 1e-3 against {CLOSE:g} "
          f"times it, either side stronger). An agent shows the three modes when some pair of small, nearly equal "
          f"inputs (at most {SMALL:g}, equal or {CLOSE:g} apart) oscillates and some such unequal pair's longer burst is on the side "
          f"opposite the stronger signal, most pairs two or more decades apart settle with only the opposite motor "
          f"active (above {ACTIVE:.0%} of the window), and every large equal pair (>= {LARGE:g}) settles with both "
          "motors active. Reproduced if some agent shows all three; partly if some agent shows two; otherwise not.",
          (STANDARD,), clamped_modes),
]
