"""Deform a template from a session with MVC, LME and ARAP; print their timings and fit.

Run: ./run python docs/python/deform_template.py [SESSION]
(default: datasets/sessions/man_front_legs.json, the CGAL man with one guided contour).
"""
import os
import sys

import sketchbench as sb

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
session = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "datasets", "sessions", "man_front_legs.json")

print(f"{'method':6} {'setup ms':>9} {'solve ms':>9} {'total ms':>9} {'fit px':>7} {'max px':>7} {'flipped':>7}")
results = {}
for method in ("mvc", "lme", "arap"):
    r = sb.deform_template(session, method=method)  # the template named in the session, as `sketchbench deform` runs it
    results[method] = r
    print(f"{method:6} {r.setup_ms:9.1f} {r.solve_ms:9.1f} {r.total_ms:9.1f} {r.fit_mean_px:7.2f} {r.fit_max_px:7.2f} {r.flipped_faces:7d}")

# The same deformation by hand, factor once and solve many: LME on the handles the pipeline chose.
r = results["lme"]
editor = sb.LaplacianEditor(r.start_V, r.F, r.handles, region=sb.deformation_region(r.start_V, r.F, r.handles, r.targets))
halfway = editor.solve(r.start_V[r.handles] + 0.5 * (r.targets - r.start_V[r.handles]))
full = editor.solve(r.targets)
print(f"LME by hand: {len(r.handles)} handles, region {editor.region_size} vertices, "
      f"factorised in {editor.setup_ms:.1f} ms; halfway moves at most {abs(halfway - r.start_V).max():.4f}, "
      f"the full targets {abs(full - r.start_V).max():.4f}")
