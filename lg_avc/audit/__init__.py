"""The audit: the printed values (data only), the ledger that compares them with
the model, the one registry of reproducers, the hypotheses about what the
thesis simulated, the errata and their symbolic derivations (sympy is used
only here), and the claim checks.
"""

from lg_avc.audit.ledger import (  # noqa: F401
    LedgerRow,
    ledger,
    ledger_csv,
    status_counts,
    write_ledger_csv,
)
from lg_avc.audit.printed import (  # noqa: F401
    PRINTED_VALUES,
    PrintedValue,
    printed_value,
    printed_values,
)
from lg_avc.audit.registry import REPRODUCERS, RegistryError  # noqa: F401
from lg_avc.audit.reproduction import (
    STATUSES,
    Explanation,
    Reproduction,
    accepted_explanation,
    judge,
)  # noqa: F401
from lg_avc.audit.rule_check import RuleCheck, table_4_1_check  # noqa: F401

__all__ = [
    "PrintedValue",
    "PRINTED_VALUES",
    "printed_values",
    "printed_value",
    "STATUSES",
    "Explanation",
    "Reproduction",
    "accepted_explanation",
    "judge",
    "LedgerRow",
    "ledger",
    "ledger_csv",
    "write_ledger_csv",
    "status_counts",
    "REPRODUCERS",
    "RegistryError",
    "RuleCheck",
    "table_4_1_check",
]
