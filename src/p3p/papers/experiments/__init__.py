"""The papers' experiments, one module per figure or claim group, each returning
:class:`p3p.papers.claims.Claim` records (and writing its figures) for ``p3p reproduce`` and
``python -m p3p.papers``. May import anything of p3p but the CLI."""
