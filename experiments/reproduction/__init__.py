"""Reproduction of Beer & Gallagher (1992) with evodyn: run plan, runs, measures, claims, report."""
