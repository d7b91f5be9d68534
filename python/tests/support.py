"""Exact checks on doubles with Python's decimal module (exact for every double), sharing no
code with qwell's MPFR test of faithfulness."""
import decimal
import math

decimal.getcontext().prec = 2000


def enclosure(certified):
    """[value - radius, value + radius] of a Certified, exactly."""
    v, r = decimal.Decimal(certified.value), decimal.Decimal(certified.radius)
    return v - r, v + r


def is_faithful(d, lo, hi):
    """Whether the double d is one of the two doubles bracketing every point t of [lo, hi]:
    prev(d) < t < next(d) for all of them (then d is RU(t) below d, t itself, RD(t) above).
    False also where [lo, hi] is too wide to decide it."""
    if math.isnan(d):
        return False
    below, above = math.nextafter(d, -math.inf), math.nextafter(d, math.inf)
    lower = decimal.Decimal(below) if math.isfinite(below) else -decimal.Decimal("1e400")
    upper = decimal.Decimal(above) if math.isfinite(above) else decimal.Decimal("1e400")
    return lower < lo and hi < upper


def nearest_double_decided(d, lo, hi):
    """Whether d is the double nearest to every point of [lo, hi]."""
    D = decimal.Decimal(d)
    below, above = decimal.Decimal(math.nextafter(d, -math.inf)), decimal.Decimal(math.nextafter(d, math.inf))
    return (below + D) / 2 < lo and hi < (D + above) / 2
