"""Ledger reproducers, one module per chapter; :mod:`lg_avc.audit.registry` merges them."""
