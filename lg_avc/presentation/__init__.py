"""Presentation: the figure style and plot helpers, tables, and the interactive explorers."""
