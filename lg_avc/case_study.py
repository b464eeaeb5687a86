"""Placeholder: filled by its issue. Registers ledger reproducers."""

REPRODUCERS: dict = {}
