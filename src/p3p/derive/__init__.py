"""Re-derivation of the exact side's tables (src/p3p/exact/data) on Singular: comprehensive
Gröbner systems (Kapur–Sun–Wang), the zero decomposition, the maps to both papers' branches.
May import p3p.exact and the Singular binary of the ``derive`` extra; the library never imports it."""
