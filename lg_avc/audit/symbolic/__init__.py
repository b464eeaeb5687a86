"""Symbolic derivations (sympy) from the equations of motion: the AVC model
(:mod:`.avc`) and the quarter cars of Chapter V (:mod:`.quarter_car`).
"""
