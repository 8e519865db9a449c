#!/usr/bin/env python3
"""Writes sample_sketch.json: the embedded default sketch, a front-view
character outline (head, torso, arms, legs) drawn as timed, pressure-varying
strokes on a 1024 x 1024 canvas. Re-run to regenerate; the output is committed."""
import json, math

def stroke(points, speed=900.0):
    """points: [(x, y)]; time from arc length at `speed` px/s, pressure rising then falling."""
    out, t, n = [], 0.0, len(points)
    for i, (x, y) in enumerate(points):
        if i:
            t += math.dist(points[i - 1], (x, y)) / speed
        p = 0.55 + 0.4 * math.sin(math.pi * i / max(1, n - 1))
        out.append([round(x, 2), round(y, 2), round(t, 4), round(p, 3)])
    return {"points": out}

def arc(cx, cy, rx, ry, a0, a1, n=40):
    return [(cx + rx * math.cos(math.radians(a0 + (a1 - a0) * k / (n - 1))),
             cy + ry * math.sin(math.radians(a0 + (a1 - a0) * k / (n - 1)))) for k in range(n)]

def curve(*ctrl, n=30):
    """Catmull-Rom through the control points."""
    pts = []
    c = [ctrl[0]] + list(ctrl) + [ctrl[-1]]
    for i in range(1, len(c) - 2):
        p0, p1, p2, p3 = c[i - 1], c[i], c[i + 1], c[i + 2]
        for k in range(n):
            t = k / n
            pts.append(tuple(0.5 * ((2 * p1[j]) + (-p0[j] + p2[j]) * t + (2 * p0[j] - 5 * p1[j] + 4 * p2[j] - p3[j]) * t * t
                                    + (-p0[j] + 3 * p1[j] - 3 * p2[j] + p3[j]) * t ** 3) for j in range(2)))
    pts.append(ctrl[-1])
    return pts

strokes = [
    stroke(arc(512, 150, 62, 78, -90, 270, 60)),                                    # head
    stroke(curve((478, 225), (470, 262), (400, 292), (350, 330), (318, 430), (300, 540), (282, 610))),  # left shoulder + arm outer
    stroke(curve((546, 225), (554, 262), (624, 292), (674, 330), (706, 430), (724, 540), (742, 610))),  # right
    stroke(curve((372, 380), (388, 470), (392, 540), (410, 600))),                   # left flank
    stroke(curve((652, 380), (636, 470), (632, 540), (614, 600))),                   # right flank
    stroke(curve((410, 600), (420, 700), (440, 820), (448, 930), (470, 960))),      # left leg outer
    stroke(curve((614, 600), (604, 700), (584, 820), (576, 930), (554, 960))),      # right leg outer
    stroke(curve((498, 640), (490, 760), (486, 880), (490, 950))),                  # left leg inner
    stroke(curve((526, 640), (534, 760), (538, 880), (534, 950))),                  # right leg inner
]
sketch = {"format": "sketchbench-sketch", "version": 1, "canvas": [1024, 1024], "strokes": strokes,
          "anchors": [], "joints": []}
with open("sample_sketch.json", "w") as f:
    json.dump(sketch, f, separators=(",", ":"))
    f.write("\n")
