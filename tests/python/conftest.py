"""Shared fixtures of the Python tests (ctest runs each file: python.NAME)."""
import os
import subprocess

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("SB_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
CLI = os.environ.get("SB_CLI", os.path.join(SOURCE_DIR, "build", "workbench", "cli", "sketchbench"))
SHARED_DATASETS = os.environ.get("SKETCHBENCH_DATASETS", os.path.join(SOURCE_DIR, "..", "shared", "datasets"))


def uv_sphere(n_theta=24, n_phi=48, radius=1.0):
    """A closed, counter-clockwise UV sphere: V (n, 3), F (m, 3)."""
    V = [(0.0, 0.0, radius)]
    for i in range(1, n_theta):
        t = np.pi * i / n_theta
        for j in range(n_phi):
            p = 2 * np.pi * j / n_phi
            V.append((radius * np.sin(t) * np.cos(p), radius * np.sin(t) * np.sin(p), radius * np.cos(t)))
    V.append((0.0, 0.0, -radius))
    F = []
    ring = lambda i, j: 1 + (i - 1) * n_phi + (j % n_phi)
    for j in range(n_phi):
        F.append((0, ring(1, j), ring(1, j + 1)))
    for i in range(1, n_theta - 1):
        for j in range(n_phi):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            F += [(a, c, d), (a, d, b)]
    last = len(V) - 1
    for j in range(n_phi):
        F.append((last, ring(n_theta - 1, j + 1), ring(n_theta - 1, j)))
    return np.array(V, dtype=float), np.array(F, dtype=np.int32)


def grid(n=11, size=1.0):
    """An n x n vertex grid in the z = 0 plane, (V, F, boundary vertex indices)."""
    xs = np.linspace(0, size, n)
    V = np.array([(x, y, 0.0) for y in xs for x in xs])
    F = []
    for r in range(n - 1):
        for c in range(n - 1):
            a, b, d = r * n + c, r * n + c + 1, (r + 1) * n + c
            F += [(a, b, d + 1), (a, d + 1, d)]
    boundary = [i for i in range(n * n) if i % n in (0, n - 1) or i // n in (0, n - 1)]
    return V, np.array(F, dtype=np.int32), np.array(boundary, dtype=np.int32)


@pytest.fixture
def sphere():
    return uv_sphere()


@pytest.fixture
def cli():
    if not os.path.exists(CLI):
        pytest.skip(f"the sketchbench command is not built ({CLI})")
    return CLI


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def has_display():
    return bool(os.environ.get("DISPLAY"))
