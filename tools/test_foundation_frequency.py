#!/usr/bin/env python3
"""The closed form of tools/foundation_frequency.py against its own limits: the root of
beta tan(beta) = mu, the layer's quarter-wave frequency for a massless foundation, and the
spring-mass frequency sqrt(K / (m_f + m_col / 3)) for a heavy one."""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import foundation_frequency as ff  # noqa: E402


def check(ok, what):
    if not ok:
        sys.exit(f"FAILED: {what}")


for mu in (0.01, 0.5, 1.0, 9.4, 1e3):
    b = ff.beta_of(mu)
    check(abs(b * math.tan(b) - mu) <= 1e-9 * max(1.0, mu), f"beta tan beta = {mu}")

height, width, count = 0.27, 0.6, 3000.0
rho_b = ff.RHO_GRAIN * count * ff.MEAN_GRAIN_AREA / (width * height)
c = math.sqrt(ff.E_2D / (1 - ff.NU**2) / rho_b)
f_light, quarter = ff.model(height, width, count, 1.0, 0.1, 1e-6)
check(abs(f_light - quarter) <= 1e-4 * quarter, "a massless foundation rings at c / (4 H)")
check(abs(quarter - c / (4 * height)) <= 1e-12 * quarter, "c / (4 H)")
heavy = 1e5
f_heavy, _ = ff.model(height, width, count, 1.0, 0.1, heavy)
column = 0.1 + height
k = ff.E_2D / (1 - ff.NU**2) * column / height
m_col = rho_b * column * height
spring = math.sqrt(k / (heavy + m_col / 3)) / (2 * math.pi)
check(abs(f_heavy - spring) <= 1e-3 * spring, "a heavy foundation rings as the spring-mass")
print("foundation_frequency: ok")
