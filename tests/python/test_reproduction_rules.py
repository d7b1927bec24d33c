"""The reproduction report's rule for counts out of n (experiments/reproduction/claims.py)."""
import sys

import pytest

from conftest import SOURCE

sys.path.insert(0, str(SOURCE / "experiments"))
from reproduction.claims import NOT, PARTLY, REPRODUCED, count_verdict, fisher_exact_p  # noqa: E402


def test_fisher_matches_the_hypergeometric_tails():
    # 5 of 11 against 11 of 11: two tables as extreme, each C(11,5) / C(22,16).
    assert fisher_exact_p(5, 11, 11, 11) == pytest.approx(2 * 462 / 74613)
    assert fisher_exact_p(5, 5, 4, 5) == 1.0
    assert fisher_exact_p(0, 10, 10, 10) == pytest.approx(2 / 184756)
    assert fisher_exact_p(3, 7, 4, 9) == pytest.approx(fisher_exact_p(4, 9, 3, 7))


def test_counts_are_judged_by_consistency_not_equality():
    assert count_verdict(5, 5, 4, 5)[0] == REPRODUCED    # "four of five" does not forbid five
    assert count_verdict(9, 11, 11, 11)[0] == REPRODUCED
    assert count_verdict(5, 11, 11, 11)[0] == PARTLY
    assert count_verdict(0, 11, 11, 11)[0] == NOT
    assert count_verdict(0, 3, 2, 3) == (NOT, pytest.approx(0.4))  # consistent, but nothing succeeded
