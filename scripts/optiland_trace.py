#!/usr/bin/env python3
"""Traces the rays of `flarefit bench trace --against optiland` with optiland.

Reads one JSON file (written by the bench) naming a lens path already unfolded into
sequential surfaces: each surface's vertex z (mm), radius (mm, 0 = flat), the refractive
index after it at the bench's wavelength, and whether it is a mirror (a ghost bounce). Builds
the optiland model from it (ideal materials at that one wavelength, no clear apertures: the
bench compares unbounded rays, as flarefit's outputs are), traces the bench's grid of a
collimated beam from the entrance plane to the sensor plane in one numpy call, and prints
one JSON object on stdout: the trace time in seconds (best of `repeats`), the ray count, and
the sensor (x, y) in mm of the sample rays the bench asked for, per beam angle (null where
optiland lost the ray). The rays are built before the clock starts.

Usage: python3 scripts/optiland_trace.py REQUEST.json
"""

import json
import math
import sys
import time

import numpy as np
from optiland.materials import IdealMaterial
from optiland.optic import Optic
from optiland.rays import RealRays


def build_optic(request):
    """The optiland model: object at infinity, the unfolded surfaces, the sensor plane."""
    optic = Optic()
    optic.surfaces.add(index=0, thickness=np.inf)
    surfaces = request["surfaces"]
    # Vertex positions become signed spacings (negative after an odd number of mirrors).
    vertices = [s["vertex_z_mm"] for s in surfaces] + [request["sensor_z_mm"]]
    for i, surface in enumerate(surfaces):
        material = "mirror" if surface["mirror"] else IdealMaterial(n=surface["index_after"])
        radius = surface["radius_mm"]
        optic.surfaces.add(
            index=i + 1,
            radius=np.inf if radius == 0.0 else radius,
            thickness=vertices[i + 1] - vertices[i],
            material=material,
            is_stop=(i == request["stop_surface"]),
        )
    optic.surfaces.add(index=len(surfaces) + 1)
    return optic


def grid_rays(request):
    """The bench's grid: n × n points on the entrance plane, row-major, row along y."""
    grid = request["grid"]
    n = grid["samples_per_side"]
    half = grid["half_width_mm"]
    steps = np.arange(n, dtype=float)
    line = -half + (2.0 * half) * steps / (n - 1)
    y, x = np.meshgrid(line, line, indexing="ij")
    x = x.ravel()
    y = y.ravel()
    count = x.size
    return lambda theta: RealRays(
        x.copy(),
        y.copy(),
        np.full(count, request["entrance_z_mm"]),
        np.zeros(count),
        np.full(count, math.sin(theta)),
        np.full(count, math.cos(theta)),
        np.ones(count),
        np.full(count, request["wavelength_nm"] / 1000.0),
    )


def main():
    with open(sys.argv[1], encoding="utf-8") as file:
        request = json.load(file)
    optic = build_optic(request)
    make_rays = grid_rays(request)
    best = math.inf
    traced = []
    for _ in range(request["repeats"]):
        beams = [make_rays(theta) for theta in request["thetas_rad"]]
        traced = []
        start = time.perf_counter()
        for rays in beams:
            optic.surface_group.trace(rays, skip=1, record=False)
            traced.append(rays)
        best = min(best, time.perf_counter() - start)
    samples = request["sample_indices"]
    sensor = []
    for rays in traced:
        x = np.asarray(rays.x)
        y = np.asarray(rays.y)
        lost = ~np.isfinite(x) | ~np.isfinite(y)
        sensor.append([None if lost[i] else [float(x[i]), float(y[i])] for i in samples])
    print(
        json.dumps(
            {
                "seconds": best,
                "rays": int(sum(np.asarray(r.x).size for r in traced)),
                "sensor_mm": sensor,
            }
        )
    )


if __name__ == "__main__":
    main()
