"""Claims of the thesis tested against computed quantities."""
