"""The elastic tendon of De Groote et al. 2016 evaluated by SymPy (sympy.physics.biomechanics,
its tendon-force-explicit musculotendon), an implementation independent of liftchain's, for
tests/effort/hill.rs: the rate of the normalised tendon force of the Hill press's five muscles
(their source parameters, docs/parameters.md) at states drawn with a fixed seed.

Run `python3 tests/data/degroote2016_tendon.py > tests/data/degroote2016_tendon.csv`
(SymPy >= 1.13). Each row: muscle, F0 (N), optimal fibre and tendon slack lengths (m),
pennation (rad), unit length (m), its lengthening speed (m/s), activation, tendon force over
F0, and dF/dt (1/s, 17 significant digits).
"""
import math
import random

import sympy as sm
import sympy.physics.mechanics as me
from sympy.physics.biomechanics import (
    MusculotendonDeGroote2016,
    MusculotendonFormulation,
    ZerothOrderActivation,
)

# name, F0, optimal fibre, tendon slack, pennation: src/hill/press.rs's constants.
MUSCLES = [
    ("DELT1", 556.8, 0.1752, 0.0313, 0.383972435439),
    ("PECM1", 983.4, 0.1025, 0.048, 0.296705972839),
    ("tric_long", 798.52, 0.165, 0.1484, 0.2094),
    ("tric_lat", 624.3, 0.0863, 0.1017, 0.17),
    ("tric_med", 624.3, 0.0861, 0.0941, 0.157),
]

# The unit's length and speed as a coordinate of a straight path.
q, u = me.dynamicsymbols("q u")
frame = me.ReferenceFrame("N")
origin = me.Point("O")
insertion = origin.locatenew("P", q * frame.x)
origin.set_vel(frame, 0)
insertion.set_vel(frame, u * frame.x)
F0, lopt, lts, alpha = sm.symbols("F0 lopt lts alpha", positive=True)
unit = MusculotendonDeGroote2016.with_defaults(
    "m",
    me.LinearPathway(origin, insertion),
    ZerothOrderActivation("m"),
    musculotendon_dynamics=MusculotendonFormulation.TENDON_FORCE_EXPLICIT,
    tendon_slack_length=lts,
    peak_isometric_force=F0,
    optimal_fiber_length=lopt,
    maximal_fiber_velocity=10 * lopt,
    optimal_pennation_angle=alpha,
)
(force,) = unit.state_vars
(activation,) = unit.input_vars
l, v, a, f = sm.symbols("l v a f")
rate = (
    unit.rhs()[0]
    .subs({u: v, sm.Derivative(q, me.dynamicsymbols._t): v})
    .subs({q: l, activation: a, force: f})
    .doit()
)
rate = sm.lambdify((F0, lopt, lts, alpha, l, v, a, f), rate, "mpmath")

rng = random.Random(2016)
print("muscle,f0_n,optimal_fibre_m,tendon_slack_m,pennation_rad,length_m,speed_mps,activation,tendon_force,rate_per_s")
for name, f0, l_opt, l_ts, pen in MUSCLES:
    rows = 0
    while rows < 40:
        f_t = rng.uniform(-0.2, 1.2)
        # The tendon at its length for the force, the fibre 0.6 to 1.5 optimal lengths.
        tendon = l_ts * (0.995 + math.log((f_t + 0.25) / 0.2) / 33.93669377311689)
        fibre = l_opt * rng.uniform(0.6, 1.5)
        height = l_opt * math.sin(pen)
        if fibre <= height:
            continue
        length = tendon + math.sqrt(fibre**2 - height**2)
        speed = rng.uniform(-1.0, 1.0)
        act = rng.uniform(0.01, 1.0)
        value = rate(f0, l_opt, l_ts, pen, length, speed, act, f_t)
        print(f"{name},{f0!r},{l_opt!r},{l_ts!r},{pen!r},{length!r},{speed!r},{act!r},{f_t!r},{sm.Float(value, 17)}")
        rows += 1
