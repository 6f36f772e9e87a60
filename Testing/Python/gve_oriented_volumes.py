"""Small volumes whose files place them in space in the ways ParaView 5.11's
readers drop (issue 25): negative, permuted and oblique NRRD space
directions, right- and left-anterior-superior NRRDs, a detached header, a MetaImage
TransformMatrix, and a NRRD with a one-voxel first axis. Each holds a dim
background and a bright box off the centre, so where the box lands in world
coordinates tells whether a label map lines up with its source."""
import math
import os

import numpy

SHAPE = (24, 20, 16)  # x, y, z sizes (x fastest in the file)


def _volume(shape=SHAPE):
    nx, ny, nz = shape
    v = numpy.full((nz, ny, nx), 20, dtype=numpy.int16)
    # An axis of one voxel keeps its voxel in the box.
    v[nz // 4: nz // 2 + 1, ny // 5: max(1, ny // 2), nx // 6: max(1, nx // 2)] = 200
    rng = numpy.random.default_rng(3)
    return (v + rng.integers(-3, 4, size=v.shape)).astype(numpy.int16)


def _rotation_z(degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]  # axis vectors, one a row


def _vec(v):
    return "(" + ",".join(repr(float(x)) for x in v) + ")"


def _write_nrrd(path, data, sizes, axes, origin, space="left-posterior-superior", detached=False):
    """axes: one direction vector (with its spacing) per file axis."""
    header = ["NRRD0004", "type: short", "dimension: %d" % len(sizes), "space: " + space,
              "sizes: " + " ".join(str(s) for s in sizes),
              "space directions: " + " ".join(_vec(a) for a in axes),
              "kinds: " + " ".join("domain" for _ in sizes), "endian: little",
              "encoding: raw", "space origin: " + _vec(origin)]
    raw = data.astype("<i2").tobytes()
    if detached:
        raw_name = os.path.basename(path)[:-5] + ".raw"
        header.append("data file: " + raw_name)
        with open(os.path.join(os.path.dirname(path), raw_name), "wb") as f:
            f.write(raw)
        with open(path, "w") as f:
            f.write("\n".join(header) + "\n")
        return
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n\n").encode())
        f.write(raw)


def _write_mha(path, data, sizes, spacing, offset, matrix):
    header = ["ObjectType = Image", "NDims = 3", "BinaryData = True", "BinaryDataByteOrderMSB = False",
              "CompressedData = False",
              "TransformMatrix = " + " ".join(repr(float(x)) for row in matrix for x in row),
              "Offset = " + " ".join(repr(float(x)) for x in offset),
              "CenterOfRotation = 0 0 0", "AnatomicalOrientation = RAI",
              "ElementSpacing = " + " ".join(repr(float(x)) for x in spacing),
              "DimSize = " + " ".join(str(s) for s in sizes),
              "ElementType = MET_SHORT", "ElementDataFile = LOCAL"]
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode())
        f.write(data.astype("<i2").tobytes())


def write_cases(folder):
    """Writes every case into folder; returns {name: path}."""
    os.makedirs(folder, exist_ok=True)
    v = _volume()
    spacing = (0.8, 1.1, 1.5)
    cases = {}

    def scaled(rows):
        return [[x * spacing[i] for x in row] for i, row in enumerate(rows)]

    def nrrd(name, rows, origin, **kw):
        path = os.path.join(folder, name + (".nhdr" if kw.get("detached") else ".nrrd"))
        _write_nrrd(path, v, SHAPE, scaled(rows), origin, **kw)
        cases[name] = path

    nrrd("negative", [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], (100.0, -20.0, 40.0))
    nrrd("permuted", [[0, 1, 0], [1, 0, 0], [0, 0, 1]], (5.0, 6.0, 7.0))
    nrrd("oblique", _rotation_z(30.0), (-12.0, 3.0, 8.0))
    nrrd("ras", [[1, 0, 0], [0, 1, 0], [0, 0, 1]], (10.0, 20.0, 30.0), space="right-anterior-superior")
    nrrd("las", [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], (-7.0, 8.0, 9.0), space="left-anterior-superior")
    nrrd("detached", [[0, 0, 1], [1, 0, 0], [0, 1, 0]], (1.0, 2.0, 3.0), detached=True)
    nrrd("identity", [[1, 0, 0], [0, 1, 0], [0, 0, 1]], (4.0, -5.0, 6.0))
    mha = os.path.join(folder, "transform.mha")
    _write_mha(mha, v, SHAPE, spacing, (5.0, 6.0, 7.0), _rotation_z(-40.0))
    cases["transform"] = mha
    # A volume whose first file axis has one voxel (a sagittal slab).
    slab = _volume((1, 40, 50))
    path = os.path.join(folder, "slab.nrrd")
    _write_nrrd(path, slab, (1, 40, 50), [[2.0, 0, 0], [0, 0.5, 0], [0, 0, 0.7]], (-3.0, 4.0, 5.0))
    cases["slab"] = path
    return cases
