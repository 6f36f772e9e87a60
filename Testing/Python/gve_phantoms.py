"""Volumes the first-picture test and benchmark generate (numpy, no files
outside a temporary folder): CT-like phantoms whose materials are known, so
what the start hides or shows can be measured against the truth."""

import numpy


def _blur(v, sigma):
    """Separable Gaussian blur (partial-volume effect of a scanner)."""
    radius = max(1, int(3 * sigma + 0.5))
    t = numpy.arange(-radius, radius + 1, dtype=numpy.float64)
    kernel = numpy.exp(-0.5 * (t / sigma) ** 2)
    kernel /= kernel.sum()
    for axis in range(3):
        v = numpy.apply_along_axis(lambda row: numpy.convolve(row, kernel, mode="same"), axis, v)
    return v


def container(n=112, seed=5, noise=4.0):
    """A thin-walled container whose wall value lies close to the air's, an
    object inside it and a support under it: the case of a CT of a ceramic
    pot with something inside, on foam. Returns (values uint8 (z, y, x),
    truth int8 of the same shape: 0 air, 1 wall, 2 object, 3 support).

    Air 20, wall 32 (2 voxels thick), object 45, support 70, noise 4, blur
    0.8 voxel. The wall's values lie inside the air's noise after the blur,
    and the object's a little above: in value x gradient the air, the wall
    and the object form one ridge, and the k = 6 cut's lowest region holds
    all three (the landed Suggested start hid 98 % of the wall and 99.6 %
    of the object, 11 % of the voxels above Otsu's threshold; only the
    support showed)."""
    rng = numpy.random.default_rng(seed)
    z, y, x = numpy.mgrid[0:n, 0:n, 0:n].astype(numpy.float64)
    c = (n - 1) / 2.0
    truth = numpy.zeros((n, n, n), dtype=numpy.int8)
    # The support: a foam slab under the container.
    floor = 0.18 * n
    support = (z < floor) & (z > 0.06 * n) & (numpy.abs(x - c) < 0.38 * n) & (numpy.abs(y - c) < 0.38 * n)
    truth[support] = 3
    # The container: an upright cylinder with a bottom, open at the top.
    rr = numpy.sqrt((x - c) ** 2 + (y - c) ** 2)
    radius, wall, top = 0.34 * n, 2.0, 0.86 * n
    shell = (rr < radius) & (z >= floor) & (z < top) & ((rr >= radius - wall) | (z < floor + wall))
    truth[shell] = 1
    # The object inside: two lobes and a thin limb, well inside the wall.
    lobe1 = ((x - c + 0.1 * n) ** 2 + (y - c) ** 2) / (0.12 * n) ** 2 + ((z - 0.45 * n) / (0.16 * n)) ** 2 < 1
    lobe2 = ((x - c - 0.12 * n) ** 2 + (y - c + 0.05 * n) ** 2 + (z - 0.62 * n) ** 2) < (0.09 * n) ** 2
    limb = (numpy.abs(y - c) < 2.5) & (numpy.abs(z - 0.55 * n) < 2.5) & (numpy.abs(x - c) < 0.22 * n)
    truth[lobe1 | lobe2 | limb] = 2
    values = numpy.array([20.0, 32.0, 45.0, 70.0])[truth]
    values = _blur(values, 0.8)
    values += rng.normal(0.0, noise, values.shape)
    return numpy.clip(numpy.rint(values), 0, 255).astype(numpy.uint8), truth


def layered(n=96, seed=9, noise=5.0):
    """A CT-like body: noisy air (20), a thick soft shell (95) around a
    softer interior (55), a thin dense plate (3 voxels, 180) and a small
    dense core (215) inside; blurred. Returns (values uint8, truth int8:
    0 air, 1 shell, 2 interior, 3 plate, 4 core)."""
    rng = numpy.random.default_rng(seed)
    z, y, x = numpy.mgrid[0:n, 0:n, 0:n].astype(numpy.float64)
    c = (n - 1) / 2.0
    r = numpy.sqrt((x - c) ** 2 + (y - c) ** 2 + ((z - c) * 1.2) ** 2) / n
    truth = numpy.zeros((n, n, n), dtype=numpy.int8)
    truth[r < 0.42] = 1
    truth[r < 0.34] = 2
    truth[(numpy.abs(z - c - 0.08 * n) < 1.5) & (r < 0.30)] = 3
    truth[r < 0.10] = 4
    values = numpy.array([20.0, 95.0, 55.0, 180.0, 215.0])[truth]
    values = _blur(values, 0.8)
    values += rng.normal(0.0, noise, values.shape)
    return numpy.clip(numpy.rint(values), 0, 255).astype(numpy.uint8), truth


def otsu_threshold(values):
    """Otsu's threshold of the value histogram (256 bins over the range):
    the classic foreground/background split; voxels above it are the
    foreground the start must not hide."""
    v = numpy.asarray(values, dtype=numpy.float64).ravel()
    lo, hi = float(v.min()), float(v.max())
    if hi <= lo:
        return lo
    counts, edges = numpy.histogram(v, bins=256, range=(lo, hi))
    centres = 0.5 * (edges[:-1] + edges[1:])
    w0 = numpy.cumsum(counts).astype(numpy.float64)
    w1 = w0[-1] - w0
    m = numpy.cumsum(counts * centres)
    mu0 = m / numpy.maximum(w0, 1)
    mu1 = (m[-1] - m) / numpy.maximum(w1, 1)
    between = w0 * w1 * (mu0 - mu1) ** 2
    return float(edges[int(numpy.argmax(between[:-1])) + 1])
