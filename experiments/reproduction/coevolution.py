"""What the body co-evolution experiments share: arms of runs per seed brought up to date, the body
genes of a run's chosen genome and of every generation's best, the figure of those genes, a
scatter of outcomes per arm, and the table of runs."""
import csv
import json


def evolve_arms(folders, seeds, arms, spec_of):
    """Brings every (seed, arm) run up to date, seed by seed; yields seed, arm, folder and what was
    done (reused, resumed, ...). spec_of(arm, seed) -> RunSpec."""
    for seed in seeds:
        for arm in arms:
            spec = spec_of(arm, seed)
            done = folders.bring_up_to_date(spec)
            yield seed, arm, folders.folder(spec), done


def chosen_genes(folder, genes):
    """The body genes among the parameters of a run's best.json (empty for a fixed body)."""
    best = json.loads((folder / "best.json").read_text())
    return {n: v for n, v in zip(best["parameter_names"], best["parameters"]) if n in genes}


def lineage_genes(folder, genes):
    """Generations and, per gene, its value in each generation's best (lineage.csv)."""
    with open(folder / "lineage.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return [int(r["generation"]) for r in rows], {g: [float(r[g]) for r in rows] for g in genes}


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def gene_figure(path, lineages, shipped, title, shipped_label, unit=lambda gene: ""):
    """One panel per gene: its value in each generation's best, a line per seed, the shipped value
    dashed. lineages: {seed: lineage_genes(...)}; shipped: {gene: value}."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(shipped), figsize=(4.4 * len(shipped), 3.8))
    for axis, (gene, value) in zip(axes, shipped.items()):
        for seed, (generations, genes) in sorted(lineages.items()):
            axis.plot(generations, genes[gene], label=f"seed {seed}", lw=1.2)
        axis.axhline(value, color="black", ls="--", lw=0.8, label=shipped_label)
        axis.set_title(gene + unit(gene))
        axis.set_xlabel("generation")
    axes[0].set_ylabel("value in the generation's best")
    axes[-1].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def outcome_figure(path, results, looks, x, y, labels, decorate=lambda axis: None):
    """A point per run, a marker and colour per arm. results: {(arm, seed): measures}; looks:
    {arm: (marker, colour, label)}; x, y: measure names; labels: (x label, y label, title)."""
    plt = pyplot()
    fig, axis = plt.subplots(figsize=(6, 4.2))
    for arm, (marker, colour, label) in looks.items():
        runs = [r for (a, _), r in results.items() if a == arm]
        if runs:
            axis.scatter([r[x] for r in runs], [r[y] for r in runs], marker=marker, color=colour, label=label,
                         s=50, alpha=0.8)
    xlabel, ylabel, title = labels
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel)
    decorate(axis)
    axis.legend()
    axis.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def table(results, seeds, arms, columns, genes):
    """A Markdown row per run: seed, arm, the columns [(header, r -> text)], then each gene's value
    ("shipped" where the arm's body is fixed)."""
    headers = ["seed", "body", *(h for h, _ in columns), *(g.removeprefix("body.").replace("_", " ") for g in genes)]
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    for seed in seeds:
        for arm in arms:
            r = results[(arm, seed)]
            cells = [str(seed), arm, *(text(r) for _, text in columns),
                     *(f"{r['genes'][g]:.3g}" if g in r["genes"] else "shipped" for g in genes)]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
