"""The Cranium's exploration carried to headsq and back (issue 28; needs the
shared headsq_ct.nhdr): the bone and the soft tissue carried as the
thresholds give them (Testing/Benchmarks/evaluate_carry_over_ct.py, whose
numbers docs/carry-over.md reports), and the carry cuts no piece the
exploration did not have. headsq's hidden air, found by place inside the
Cranium's hidden air and cut out of it, changed nothing shown, but the
rendering band's edge around that piece (gve::GradientBands) lay on every
voxel beside the air: the Cranium's skin in bone's ivory."""

import os
import sys

import gve_testing as t

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Benchmarks"))
import evaluate_carry_over_ct as ct  # noqa: E402 (loads the plugin)

CRANIUM = os.environ.get("GVE_CRANIUM", "")
if not os.path.exists(CRANIUM):
    sys.exit("GVE_CRANIUM must name the Cranium (Debian's invesalius-examples), got %r" % CRANIUM)
# The F1 the carry reached when this test was written, less a margin
# (docs/carry-over.md: bone 0.838 / 0.853, soft tissue 0.922 / 0.939).
AT_LEAST = {"bone": 0.80, "soft tissue": 0.90}

failures = []
for (source, target), r in ct.carry_both_ways(CRANIUM, t.data_file("headsq_ct.nhdr")).items():
    for name, least in AT_LEAST.items():
        if not r["carried"][name] >= least:
            failures.append("%s -> %s: %s F1 %.3f < %.2f" % (source, target, name, r["carried"][name], least))
    if r["carried pieces"] > r["source pieces"]:
        failures.append("%s -> %s: the carry made %d regions of voxels, the exploration had %d"
                        % (source, target, r["carried pieces"], r["source pieces"]))
    print("%s -> %s: %s; pieces %d (the source's %d)" % (source, target, r["carried"], r["carried pieces"], r["source pieces"]))
if failures:
    sys.exit("\n".join(failures))
