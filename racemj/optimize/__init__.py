"""Airframe design optimisation (issue 14): multi-objective NSGA-II over the frame family, every candidate flown.

* :mod:`.problem` — the problem file (variables and bounds, objectives, tracks, pilot, constraints, budget);
* :mod:`.encoding` — design variables → an airframe YAML mapping (shape rules by construction, stated part rules);
* :mod:`.evaluate` — build, check, fast gains (:mod:`racemj.analysis.fastgains`), fly; one record per candidate;
* :mod:`.store` — the result store (one JSON per candidate, by content hash) and the jobs each candidate becomes (run by :mod:`racemj.backends`);
* :mod:`.run` — pymoo NSGA-II with mixed variables, ask–evaluate–tell, the front, knee and utopia picks;
* :mod:`.report` — front table and files, figures, ``report.md``.
"""
