"""The studies: the Table 4.1 rule and the air spring (Chapter III), the impact force, the
quarter cars of [44], [45], [46] (Chapter V), the case study (Chapter VI), cancellation,
FXLMS and feedback control (Chapter VII), the actuator and the design study."""
