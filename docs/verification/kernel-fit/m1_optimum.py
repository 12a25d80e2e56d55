#!/usr/bin/python3
# Independent high-precision optimum of I_1 (thesis Eq. 3.41) for m = 1 without the bound
# a_1 <= 1 (the case of Table F.1, whose a_1 = 1.046 > 1), used by
# tests/history/test_kernel_fit_fits.cpp (I1WithoutWeightBoundMatchesHighPrecisionOptimum).
#
# The optimum lies on the kink e_K(1) = 0, i.e. a_1 = 1/K~_1(1); there
#   e_K(tau) = tau^(-1/2) - exp(-(tau - 1)/(2 t)),
# and I_1(t) = total variation of e_K on [1, inf) = sum of |jumps| of e_K between the zeros of
# e_K' (e_K(inf) = 0). The minimum over t is found by golden section at 30 digits.
# Run: /usr/bin/python3 docs/verification/kernel-fit/m1_optimum.py
import mpmath as mp

mp.mp.dps = 30


def e(tau, t):
    return 1 / mp.sqrt(tau) - mp.exp(-(tau - 1) / (2 * t))


def de(tau, t):
    return -mp.mpf(1) / 2 * tau ** mp.mpf(-1.5) + mp.exp(-(tau - 1) / (2 * t)) / (2 * t)


def i1(t):
    # Zeros of e_K' on (1, 400 t): sign scan on log-spaced points, then findroot (bisection).
    far = 400 * max(1, t)
    n = 4000
    points = [mp.mpf(1) * (far ** (mp.mpf(k) / n)) for k in range(n + 1)]
    zeros = []
    for lo, hi in zip(points[:-1], points[1:]):
        if mp.sign(de(lo, t)) != mp.sign(de(hi, t)):
            zeros.append(mp.findroot(lambda x: de(x, t), (lo, hi), solver='bisect'))
    nodes = [mp.mpf(1)] + zeros
    total = abs(e(1, t))
    for lo, hi in zip(nodes[:-1], nodes[1:]):
        total += abs(e(hi, t) - e(lo, t))
    return total + abs(e(nodes[-1], t))  # monotone to e_K(inf) = 0 beyond the last extremum


lo, hi = mp.mpf('1.4'), mp.mpf('1.8')
g = (mp.sqrt(5) - 1) / 2
c, d = hi - g * (hi - lo), lo + g * (hi - lo)
fc, fd = i1(c), i1(d)
while hi - lo > mp.mpf('1e-14'):
    if fc < fd:
        hi, d, fd = d, c, fc
        c = hi - g * (hi - lo)
        fc = i1(c)
    else:
        lo, c, fc = c, d, fd
        d = lo + g * (hi - lo)
        fd = i1(d)
t = (lo + hi) / 2
a = mp.sqrt(t) * mp.exp(-(1 - 1 / t) / 2)
print('t1 =', mp.nstr(t, 12), ' a1 =', mp.nstr(a, 12), ' I1 =', mp.nstr(i1(t), 16))
# Table F.1, m = 1, for comparison: a_1 = 1.046347992, t1 = 1.581186674.
