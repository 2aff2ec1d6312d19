"""Hand-made STEP reader records (the shape of polarcad.occt.step.records) for the validator's unit tests."""

from __future__ import annotations

from typing import Any

Point = list[float]


def curve(points: list[Point], weights: list[float] | None = None, knots: list[float] | None = None) -> dict[str, Any]:
    """A record's ``curve``: a Bezier curve, or a B-spline when ``knots`` are given."""
    return {"kind": "bezier" if knots is None else "bspline", "points": points, "weights": weights, "knots": knots}


def raw(degree: int | None = None, poles=None, weights=None, knots=None) -> dict[str, Any]:
    """A record's ``raw``: OCCT's data (all None: not a Bezier or B-spline curve)."""
    return {"degree": degree, "poles": poles, "weights": weights, "knots": knots, "multiplicities": None, "periodic": False}


def edge(
    points: list[Point],
    vertices: tuple[int | None, int | None] = (None, None),
    *,
    at: tuple[Point | None, Point | None] = (None, None),
    values: tuple[Point | None, Point | None] = (None, None),
    derivatives: tuple[Point, Point] = ([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
    with_curve: bool = True,
    kind: str = "Geom_BezierCurve",
    samples: list[Any] | None = None,
) -> dict[str, Any]:
    """An edge record of the Bezier curve with control points ``points`` on native [0, 1].

    ``vertices`` are the vertex indices at its start and end (None: no vertex), placed at the curve's
    ends unless ``at`` moves them; ``values`` replace OCCT's curve values at the ends.
    """
    ends = (points[0], points[-1])
    record: dict[str, Any] = {
        "type": kind,
        "range": [0.0, 1.0],
        "reversed": False,
        "raw": raw(len(points) - 1, points),
        "curve": curve(points) if with_curve else None,
        "error": None,
        "vertices": [],
        "ends": [],
        "samples": samples or [],
    }
    for k in (0, 1):
        record["ends"].append({"parameter": float(k), "value": values[k] or ends[k], "derivative": derivatives[k]})
        index = vertices[k]
        point = at[k] or ends[k]
        record["vertices"].append(None if index is None else {"index": index, "point": point, "tolerance": 1e-7})
    return record
