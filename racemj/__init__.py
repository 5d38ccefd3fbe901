"""racemj: design racing-drone airframes and fly them through FPV race tracks in MuJoCo.

Conventions (units, frames, quaternion order, motor numbering) are stated once in
:mod:`racemj.conventions`; every docstring in the package follows them.
"""

__version__ = "0.1.0"
