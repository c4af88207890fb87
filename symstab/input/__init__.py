"""The input layer: the strict grammar users' strings are read through, exact numbers,
the documented limits, the models (polynomials, quasi-polynomials, transfer functions,
state space) and the readers that turn every accepted form into a model, as typed."""
