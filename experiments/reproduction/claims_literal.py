"""Claims 2, 3, 5, 6 and 7 judged again under the literal chemotaxis model (configs/chemotaxis_literal.toml:
the intensity itself as sensory input, T fixed, four far starts; docs/CHEMOTAXIS_LITERAL.md), by the
same rules, so that the report can say where reading the paper literally reproduces what evodyn's
chosen model does not."""
from dataclasses import replace

from . import claims_chemotaxis as chemotaxis, claims_search as search

SECTION = "3-4 Chemotaxis under the literal model"
LITERAL, LITERAL_RANDOM = "chemotaxis_literal", "chemotaxis_literal_random"
PREFIX = "literal_"


def twin(measure, experiment, judged_by):
    claim = next(c for c in chemotaxis.CLAIMS + search.CLAIMS if c.measure is measure)
    return replace(claim, title=f"{claim.title} (literal model)", section=SECTION, experiments=(experiment,),
                   rule=f"{claim.rule} Here over the runs of {experiment} (configs/chemotaxis_literal.toml).",
                   measure=judged_by, twin_of=claim.title)


CLAIMS = [
    twin(chemotaxis.near_patch, LITERAL, lambda study: chemotaxis.near_patch(study, (LITERAL,), PREFIX)),
    twin(chemotaxis.klinotaxis, LITERAL, lambda study: chemotaxis.klinotaxis(study, (LITERAL,), PREFIX)),
    twin(search.standard_plateaus, LITERAL, lambda study: search.standard_plateaus(study, LITERAL, PREFIX)),
    twin(search.standard_best, LITERAL, lambda study: search.standard_best(study, LITERAL, PREFIX)),
    twin(search.random_sampling, LITERAL_RANDOM, lambda study: search.random_sampling(study, LITERAL_RANDOM, PREFIX)),
]
