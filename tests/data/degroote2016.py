"""The De Groote et al. 2016 muscle curves evaluated by SymPy (sympy.physics.biomechanics),
an implementation independent of liftchain's, for tests/effort/hill.rs: the fibre's
curves, the tendon's, and the inverses the elastic tendon takes.

Run `python3 tests/data/degroote2016.py > tests/data/degroote2016.csv` (SymPy >= 1.13).
Each row: curve name, argument, value (17 significant digits).
"""
import sympy as sm
from sympy.physics.biomechanics import (
    FiberForceLengthActiveDeGroote2016,
    FiberForceLengthPassiveDeGroote2016,
    FiberForceVelocityDeGroote2016,
    FiberForceVelocityInverseDeGroote2016,
    TendonForceLengthDeGroote2016,
    TendonForceLengthInverseDeGroote2016,
)

x = sm.Symbol("x")
curves = {
    "fl_active": (FiberForceLengthActiveDeGroote2016.with_defaults(x), (0.3, 1.9)),
    "fl_passive": (FiberForceLengthPassiveDeGroote2016.with_defaults(x), (0.8, 1.7)),
    "fv": (FiberForceVelocityDeGroote2016.with_defaults(x), (-1.2, 1.2)),
    "fv_inverse": (FiberForceVelocityInverseDeGroote2016.with_defaults(x), (0.05, 1.75)),
    "fl_tendon": (TendonForceLengthDeGroote2016.with_defaults(x), (0.99, 1.06)),
    "fl_tendon_inverse": (TendonForceLengthInverseDeGroote2016.with_defaults(x), (-0.2, 1.5)),
}
print("curve,x,value")
for name, (curve, (lo, hi)) in curves.items():
    f = sm.lambdify(x, curve.doit(), "mpmath")
    n = 61
    for i in range(n):
        xi = lo + (hi - lo) * i / (n - 1)
        print(f"{name},{xi!r},{sm.Float(f(xi), 17)}")
