"""The chapter studies, one subpackage per chapter: :mod:`.methodology`
(Chapter III), :mod:`.quarter_car` (Chapter V), :mod:`.case_study`
(Chapter VI) and :mod:`.cancellation` (Chapter VII and beyond). Each loads
when it is imported; ``import lg_avc`` does not import them.
"""
