"""Signal analysis of simulated and measured records (numpy only; scripts/plot.py, compare.py).

Every function works on plain arrays: times t [s] (strictly increasing), values, spin angles
gamma [rad]. The equations (docs/measurement-format.md "Signal analysis"):

  (SA1) resampling     v(t') linear between the two samples around t' (np.interp); NaN outside
                       [t_0, t_n-1] (no extrapolation). Exact for piecewise-linear data whose
                       knots are samples.
  (SA2) uniform grid   t_j = t_0 + j dt, dt = the median sample step, over the record
  (SA3) alignment by cross-correlation: both signals on one grid of step dt (SA1, SA2), mean
                       removed; the shift s = argmax_s sum_j a(t_j) b(t_j - s) over |s| <= s_max,
                       refined between grid steps by the parabola through the peak and its two
                       neighbours. s is added to the measured record's times.
  (SA4) alignment at an event: s = t_a* - t_b*, t* the first sample where the signal exceeds the
                       threshold (first impact: the force).
  (SA5) scores of b (measured, resampled onto a's rows) against a (simulation) over the rows both
                       cover: e = b - a; rms = sqrt(mean e^2); nrms = rms / (max a - min a);
                       peak, mean of both and their differences b - a; correlation coefficient
                       r = cov(a, b) / (std a std b); dominant frequency: the largest amplitude of
                       the spectrum (SA6) above 0 Hz.
  (SA6) amplitude spectrum on the uniform grid (SA2) with a Hann window w: A(f_k) =
                       2 |sum_j w_j v_j e^(-2 pi i k j / N)| / sum_j w_j (a sine of amplitude A0 at a
                       bin frequency gives A0), mean removed.
  (SA7) full spectrum of an orbit z = x + i y: Z(f_k) = |sum_j w_j z_j e^(-2 pi i k j / N)| /
                       sum_j w_j for f_k in (-f_s/2, f_s/2): f > 0 forward whirl (with the spin),
                       f < 0 backward. A circle z = A e^(i 2 pi f0 t) gives A at +f0; a backward one
                       B e^(-i 2 pi f0 t) gives B at -f0.
  (SA8) order components per revolution j (gamma in [gamma_0 + 2 pi j, gamma_0 + 2 pi (j+1))):
                       F_n,j = mean over the revolution's angle of z e^(-i n gamma),
                       B_n,j = mean of z e^(+i n gamma) (trapezoids in gamma); the n x order orbit
                       z_n = F_n e^(i n gamma) + B_n e^(-i n gamma) (forward and backward whirl at n
                       times the spin). Exact for z = sum_n F_n e^(i n gamma) + B_n e^(-i n gamma).
  (SA9) whirl ratio of an orbit: the signed frequency of the largest full-spectrum line (SA7)
                       divided by the mean spin frequency (> 0 forward, < 0 backward).
  (SA10) waterfall: the spectrum (SA6, or SA7 for an orbit) of consecutive windows of `window`
                       seconds (half overlapping), each placed at its mean spin speed.
"""
import math

import numpy as np


class SignalError(Exception):
    """Bad input to an analysis (too short, no overlap): names what is missing."""


def _check_t(t, what="t"):
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or len(t) < 2:
        raise SignalError("%s: needs at least 2 samples" % what)
    if not np.all(np.diff(t) > 0):
        raise SignalError("%s: times must increase strictly" % what)
    return t


def resample(t, v, t_new):
    """(SA1) v(t) linearly at t_new; NaN outside [t[0], t[-1]]."""
    t = _check_t(t)
    out = np.interp(np.asarray(t_new, dtype=float), t, np.asarray(v, dtype=float))
    out[(np.asarray(t_new) < t[0]) | (np.asarray(t_new) > t[-1])] = np.nan
    return out


def uniform_grid(t, dt=None):
    """(SA2) t_0 + j dt over [t_0, t_n-1]; dt the median step unless given."""
    t = _check_t(t)
    if dt is None:
        dt = float(np.median(np.diff(t)))
    n = int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    return t[0] + dt * np.arange(n), dt


def shift_by_xcorr(t_a, a, t_b, b, max_shift=None, dt=None):
    """(SA3) the shift s [s] to add to b's times so that b lines up with a; and the grid step."""
    t_a = _check_t(t_a, "reference")
    t_b = _check_t(t_b, "measured")
    if dt is None:
        dt = float(min(np.median(np.diff(t_a)), np.median(np.diff(t_b))))
    lo, hi = min(t_a[0], t_b[0]), max(t_a[-1], t_b[-1])
    g = lo + dt * np.arange(int(math.floor((hi - lo) / dt)) + 1)
    ga = np.interp(g, t_a, a, left=np.nan, right=np.nan)
    gb = np.interp(g, t_b, b, left=np.nan, right=np.nan)
    ma, mb = ~np.isnan(ga), ~np.isnan(gb)
    ga = np.where(ma, ga - np.nanmean(ga), 0.0)
    gb = np.where(mb, gb - np.nanmean(gb), 0.0)
    n = len(g)
    size = 1 << int(math.ceil(math.log2(2 * n)))
    c = np.fft.irfft(np.fft.rfft(ga, size) * np.conj(np.fft.rfft(gb, size)), size)
    lags = np.concatenate([np.arange(0, n), np.arange(-(n - 1), 0)])
    c = np.concatenate([c[:n], c[size - (n - 1):]])
    if max_shift is not None:
        keep = np.abs(lags * dt) <= max_shift
        c, lags = c[keep], lags[keep]
    if not np.any(c != 0):
        raise SignalError("cross-correlation: the signals do not overlap or are constant")
    k = int(np.argmax(c))
    frac = 0.0
    if 0 < k < len(c) - 1 and lags[k - 1] == lags[k] - 1 and lags[k + 1] == lags[k] + 1:
        y0, y1, y2 = c[k - 1], c[k], c[k + 1]
        den = y0 - 2 * y1 + y2
        if den < 0:
            frac = 0.5 * (y0 - y2) / den
    # c[l] = sum_j a(g_j + l dt) b(g_j): b delayed by -l dt matches a, so s = l dt
    return float((lags[k] + frac) * dt), dt


def first_exceeding(t, v, threshold):
    """The first time where v > threshold, or None."""
    idx = np.flatnonzero(np.asarray(v) > threshold)
    return None if len(idx) == 0 else float(np.asarray(t)[idx[0]])


def shift_by_event(t_a, a, t_b, b, threshold):
    """(SA4) the shift s = t_a* - t_b* at the first sample above threshold; SignalError if none."""
    ta, tb = first_exceeding(t_a, a, threshold), first_exceeding(t_b, b, threshold)
    if ta is None or tb is None:
        raise SignalError("event alignment: the %s never exceeds %g"
                          % ("simulation" if ta is None else "measured record", threshold))
    return ta - tb


def spectrum(t, v, dt=None):
    """(SA6) (frequencies [Hz], single-sided amplitudes [unit of v])."""
    g, dt = uniform_grid(t, dt)
    x = np.interp(g, t, v)
    x = x - x.mean()
    w = np.hanning(len(g))
    amp = 2.0 * np.abs(np.fft.rfft(w * x)) / w.sum()
    return np.fft.rfftfreq(len(g), dt), amp


def full_spectrum(t, x, y, dt=None):
    """(SA7) (signed frequencies [Hz] ascending, amplitudes [unit of x]): > 0 forward."""
    g, dt = uniform_grid(t, dt)
    z = np.interp(g, t, x) + 1j * np.interp(g, t, y)
    z = z - z.mean()
    w = np.hanning(len(g))
    amp = np.abs(np.fft.fft(w * z)) / w.sum()
    f = np.fft.fftfreq(len(g), dt)
    order = np.argsort(f)
    return f[order], amp[order]


def dominant_frequency(t, v):
    """The frequency [Hz] of the largest line of (SA6) above 0 Hz."""
    f, a = spectrum(t, v)
    if len(f) < 2:
        raise SignalError("spectrum: too few samples")
    return float(f[1 + int(np.argmax(a[1:]))])


def whirl_ratio(t, x, y, spin_hz):
    """(SA9) signed frequency of the largest full-spectrum line / spin frequency."""
    f, a = full_spectrum(t, x, y)
    if not spin_hz:
        return None
    return float(f[int(np.argmax(a))] / spin_hz)


def orders(gamma, z, n):
    """(SA8) per complete revolution: (first sample, F_n, B_n) of the complex orbit z (or a real
    signal: then F_n = B_n* and the n x component is 2 Re(F_n e^(i n gamma))). The revolution's
    ends are interpolated (linearly in gamma), so the mean runs over exactly 2 pi."""
    gamma = np.asarray(gamma, dtype=float)
    z = np.asarray(z, dtype=complex)
    if np.any(np.diff(gamma) <= 0):
        raise SignalError("orders: the spin angle must increase")
    rev = np.floor((gamma - gamma[0]) / (2 * math.pi) + 1e-9).astype(int)
    out = []
    for j in range(rev[-1]):
        k = np.flatnonzero(rev == j)
        if len(k) < 4:
            continue
        a0, a1 = gamma[0] + 2 * math.pi * j, gamma[0] + 2 * math.pi * (j + 1)
        g = np.concatenate([[a0], gamma[k][gamma[k] > a0], [a1]])
        zz = np.interp(g, gamma, z.real) + 1j * np.interp(g, gamma, z.imag)
        f = np.trapz(zz * np.exp(-1j * n * g), g) / (2 * math.pi)
        b = np.trapz(zz * np.exp(1j * n * g), g) / (2 * math.pi)
        out.append((int(k[0]), complex(f), complex(b)))
    return out


def order_orbit(gamma, z, n):
    """(SA8) the n x order orbit per sample (NaN outside complete revolutions)."""
    gamma = np.asarray(gamma, dtype=float)
    rev = np.floor((gamma - gamma[0]) / (2 * math.pi) + 1e-9).astype(int)
    zn = np.full(len(gamma), np.nan + 0j)
    for k0, f, b in orders(gamma, z, n):
        m = rev == rev[k0]
        zn[m] = f * np.exp(1j * n * gamma[m]) + b * np.exp(-1j * n * gamma[m])
    return zn


def waterfall(t, v, speed, window, y=None):
    """(SA10) [(mean speed [rad/s], frequencies [Hz], amplitudes)] per window of `window` s."""
    t = _check_t(t)
    out = []
    start = t[0]
    while start + window <= t[-1] + 1e-12:
        m = (t >= start) & (t < start + window)
        if np.count_nonzero(m) >= 8:
            if y is None:
                f, a = spectrum(t[m], np.asarray(v)[m])
            else:
                f, a = full_spectrum(t[m], np.asarray(v)[m], np.asarray(y)[m])
            out.append((float(np.mean(np.asarray(speed)[m])), f, a))
        start += 0.5 * window
    return out


def scores(a, b):
    """(SA5) of b against a (arrays on the same rows, NaN rows left out)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    m = ~(np.isnan(a) | np.isnan(b))
    if np.count_nonzero(m) < 2:
        raise SignalError("scores: fewer than 2 rows where both records have values")
    a, b = a[m], b[m]
    e = b - a
    rng = float(np.max(a) - np.min(a))
    rms = float(np.sqrt(np.mean(e * e)))
    sa, sb = float(np.std(a)), float(np.std(b))
    corr = None
    if sa > 0 and sb > 0:
        corr = float(np.mean((a - a.mean()) * (b - b.mean())) / (sa * sb))
    return {"rows": int(len(a)), "rms_error": rms, "nrms_error": rms / rng if rng > 0 else None,
            "peak_sim": float(np.max(a)), "peak_measured": float(np.max(b)),
            "peak_difference": float(np.max(b) - np.max(a)),
            "mean_sim": float(np.mean(a)), "mean_measured": float(np.mean(b)),
            "mean_difference": float(np.mean(b) - np.mean(a)), "correlation": corr}
