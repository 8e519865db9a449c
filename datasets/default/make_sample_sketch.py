#!/usr/bin/env python3
"""Writes sample_sketch.json: the embedded default sketch, a front-view
character drawn as two closed, timed, pressure-varying strokes (head; body
outline with arms and legs) on a 1024 x 1024 canvas, so that the 2D skeleton
(sketchbench skeleton) finds head, hands and feet. Re-run to regenerate; the
output is committed."""
import json, math

def stroke(points, speed=900.0):
    out, t, n = [], 0.0, len(points)
    for i, (x, y) in enumerate(points):
        if i:
            t += math.dist(points[i - 1], (x, y)) / speed
        p = 0.55 + 0.4 * math.sin(math.pi * i / max(1, n - 1))
        out.append([round(x, 2), round(y, 2), round(t, 4), round(p, 3)])
    return {"points": out}

def closed_curve(ctrl, n=12):
    """Closed Catmull-Rom through the control points."""
    pts, m = [], len(ctrl)
    for i in range(m):
        p0, p1, p2, p3 = ctrl[(i - 1) % m], ctrl[i], ctrl[(i + 1) % m], ctrl[(i + 2) % m]
        for k in range(n):
            t = k / n
            pts.append(tuple(0.5 * ((2 * p1[j]) + (-p0[j] + p2[j]) * t + (2 * p0[j] - 5 * p1[j] + 4 * p2[j] - p3[j]) * t * t
                                    + (-p0[j] + 3 * p1[j] - 3 * p2[j] + p3[j]) * t ** 3) for j in range(2)))
    pts.append(pts[0])
    return pts

head = [(512 + 62 * math.cos(a), 150 + 78 * math.sin(a)) for a in [2 * math.pi * k / 60 for k in range(61)]]
left = [(490, 226), (470, 262), (400, 292), (350, 330), (318, 430), (300, 540), (284, 612), (306, 618),
        (330, 540), (352, 440), (374, 392), (388, 470), (392, 540), (410, 600), (420, 700), (440, 820),
        (448, 930), (472, 962), (494, 948), (488, 880), (492, 760), (500, 650)]
right = [(1024 - x, y) for (x, y) in reversed(left)]
body = closed_curve(left + [(512, 636)] + right)
sketch = {"format": "sketchbench-sketch", "version": 1, "canvas": [1024, 1024],
          "strokes": [stroke(head), stroke(body)], "anchors": [], "joints": []}
with open("sample_sketch.json", "w") as f:
    json.dump(sketch, f, separators=(",", ":"))
    f.write("\n")
