"""The audit: the values the thesis prints (data only), their reproducers and the ledger,
hypotheses, the errata and their symbolic derivations, and the verdicts on its claims."""
