"""Figures from rheochaos result directories (matplotlib; Debian's python3-matplotlib)."""
