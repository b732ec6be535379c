"""The two papers reproduced: Gao, Hou, Tang & Cheng 2003 (CASSC, its printed criteria, the
geometric criteria of its Section 5) and Zhou & Wang 2016, every checkable claim judged
exactly (:mod:`~p3p.papers.experiments`, ``p3p reproduce``, ``python -m p3p.papers``).
May import anything of p3p but the CLI; nothing of the library imports it."""
