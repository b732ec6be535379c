"""The papers' experiments, one module per figure or claim group, each returning
:class:`p3p.experiments.claims.Claim` records (and writing its figures) for
``p3p reproduce``."""
