"""A claim of the paper: its words, the rule that decides it, and what the runs measured."""
from dataclasses import dataclass, field
from math import comb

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
    twin_of: str | None = None  # the title of the claim this one judges again under another model

    def assess(self, study):
        missing = study.missing(*self.experiments)
        if missing:
            return Finding(NOT_RUN, "not every planned run has finished at this scale: " + ", ".join(missing) + ".")
        return self.measure(study)


def decide(all_hold, some_hold):
    return REPRODUCED if all_hold else PARTLY if some_hold else NOT


# A count of successes out of n runs against the paper's count: both are read as draws of one
# success rate, compared by Fisher's exact test (two-sided), so 5 of 5 is consistent with the
# paper's "four of five" and 5 of 11 is not with "all 11".
COUNT_ALPHA = 0.05


def fisher_exact_p(k1, n1, k2, n2):
    """Two-sided p-value of Fisher's exact test for k1 successes of n1 against k2 of n2."""
    total, successes = n1 + n2, k1 + k2

    def table_probability(a):  # a successes in the first sample, the margins fixed
        return comb(n1, a) * comb(n2, successes - a) / comb(total, successes)

    observed = table_probability(k1)
    tables = range(max(0, successes - n2), min(n1, successes) + 1)
    return min(1.0, sum(p for p in map(table_probability, tables) if p <= observed * (1 + 1e-9)))


def binomial_tail(k, n, p, upper):
    """P(X >= k) if upper else P(X <= k), for X ~ Binomial(n, p)."""
    ks = range(k, n + 1) if upper else range(0, k + 1)
    return sum(comb(n, j) * p ** j * (1 - p) ** (n - j) for j in ks)


def rate_interval(k, n, level=0.95):
    """Clopper-Pearson exact interval of a rate seen as k successes of n: each end is where the
    binomial tail beyond the count has (1 - level) / 2, found by bisection."""
    alpha = (1 - level) / 2

    def solve(tail_at, target):  # tail_at(p) rises with p
        lo, hi = 0.0, 1.0
        for _ in range(60):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if tail_at(mid) < target else (lo, mid)
        return (lo + hi) / 2

    low = 0.0 if k == 0 else solve(lambda p: binomial_tail(k, n, p, upper=True), alpha)
    high = 1.0 if k == n else solve(lambda p: 1 - binomial_tail(k, n, p, upper=False), 1 - alpha)
    return low, high


def rate_text(k, n):
    """'k of n (95% interval lo-hi%)'."""
    low, high = rate_interval(k, n)
    return f"{k} of {n} (95% interval {100 * low:.0f}-{100 * high:.0f}%)"


def counted(n, noun):
    """'1 run', '3 runs'."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def count_verdict(k, n, paper_k, paper_n):
    """(verdict, p): reproduced when k of n is consistent with the paper's count and some run
    succeeded (none of three is consistent with two of three, but reproduces nothing); partly when
    some run succeeded; otherwise not."""
    p = fisher_exact_p(k, n, paper_k, paper_n)
    if k == 0 and paper_k > 0:
        return NOT, p
    return (REPRODUCED if p >= COUNT_ALPHA else PARTLY), p


def count_rule(paper_k, paper_n, earlier):
    return (f"Reproduced if our count is consistent with the paper's {paper_k} of {paper_n} by Fisher's exact test "
            f"(two-sided p >= {COUNT_ALPHA:g}, both counts read as draws of one success rate) and at least one run "
            f"succeeds; partly if it is not consistent but at least one run succeeds; otherwise not. (Rule since issue 19, chosen after the runs it judges "
            f"were seen; the earlier rule, reported beside it: {earlier})")


def count_lines(k, n, paper_k, paper_n, earlier_verdict):
    verdict, p = count_verdict(k, n, paper_k, paper_n)
    return verdict, ["", f"{rate_text(k, n)} against the paper's {paper_k} of {paper_n}: Fisher's exact p = {p:.3g}, "
                         f"{'consistent' if p >= COUNT_ALPHA else 'not consistent'}. The earlier rule's verdict: "
                         f"{earlier_verdict}."]


def yes_no(flag):
    return "yes" if flag else "no"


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
