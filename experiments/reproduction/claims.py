"""A claim of the paper: its words, the rule that decides it, and what the runs measured."""
from dataclasses import dataclass, field

REPRODUCED, PARTLY, NOT, NOT_RUN = "reproduced", "partly", "not reproduced", "not run"


@dataclass
class Finding:
    verdict: str
    why: str
    numbers: list = field(default_factory=list)   # markdown lines (tables or sentences)
    figures: list = field(default_factory=list)   # figure file names


@dataclass
class Claim:
    title: str
    section: str
    quote: str
    rule: str
    experiments: tuple
    measure: object  # Study -> Finding

    def assess(self, study):
        missing = study.missing(*self.experiments)
        if missing:
            return Finding(NOT_RUN, "not every planned run has finished at this scale: " + ", ".join(missing) + ".")
        return self.measure(study)


def decide(all_hold, some_hold):
    return REPRODUCED if all_hold else PARTLY if some_hold else NOT


def number(value):
    if value is None:
        return "-"
    if abs(value) >= 100:
        return f"{value:,.0f}"
    if abs(value) >= 1:
        return f"{value:.2f}"
    return f"{value:.3g}"


def spread_text(values):
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    mean = sum(values) / len(values)
    if len(values) == 1:
        return number(mean)
    return f"{number(mean)} (range {number(min(values))} - {number(max(values))})"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


def best_table(runs):
    """Each run's best: the selected single draw and the re-score over fresh draws."""
    rows = [(r.name, number(r.result["selected"]), f"{number(r.result['rescored'])} ± {number(r.result['rescored_std'])}",
             r.result["generations"], r.result["trials"], r.result["stop_reason"]) for r in runs]
    lines = table(["run", "best (selected draw)", "best re-scored (± sd)", "generations", "trials", "stop"], rows)
    if len(runs) > 1:
        lines += ["", f"Over these runs: selected {spread_text([r.result['selected'] for r in runs])}; "
                      f"re-scored {spread_text([r.result['rescored'] for r in runs])}."]
    return lines


def counts_text(counts):
    """{'patrol': 3, 'stop': 1} as 'patrol 3, stop 1', most common first."""
    return ", ".join(f"{k} {v}" for k, v in sorted(counts.items(), key=lambda kv: -kv[1])) or "-"
