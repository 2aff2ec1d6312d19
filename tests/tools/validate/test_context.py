"""polarcad.tools.validate.context: the uncertainty declared for the shapes' context, its unit, the choice; no OCP needed."""

from __future__ import annotations

import pytest

from polarcad.tools.validate.context import (
    DEFAULT_RELATIVE,
    ContextTolerance,
    choose_tolerance,
    context_tolerances,
    entity_types,
    parse_instances,
    unit_mm,
)

UNITS = (
    "#1=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.));\n"
    "#2=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.METRE.));\n"
    "#3=LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),#1);\n"
    "#4=(CONVERSION_BASED_UNIT('INCH',#3) LENGTH_UNIT() NAMED_UNIT(#5));\n"
    "#6=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.CENTI.,.METRE.));\n"
)


def context(label: int, uncertainty: int, value: str, unit: int) -> str:
    """An uncertainty #uncertainty of value in unit, and the context #label that assigns it (multi-line, as files write it)."""
    return (
        f"#{uncertainty}=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE({value}),#{unit},\n'distance_accuracy_value','a; b');\n"
        f"#{label}=( GEOMETRIC_REPRESENTATION_CONTEXT(3)\nGLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#{uncertainty}))\n"
        f"GLOBAL_UNIT_ASSIGNED_CONTEXT((#{unit})) REPRESENTATION_CONTEXT('','') );\n"
    )


def step(*lines: str) -> bytes:
    return ("ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n" + UNITS + "".join(lines) + "ENDSEC;\nEND-ISO-10303-21;\n").encode()


SOLID = "#90=MANIFOLD_SOLID_BREP('',#91);\n#80=AXIS2_PLACEMENT_3D('',#81,$,$);\n"


@pytest.mark.parametrize(("label", "mm"), [(1, 1.0), (2, 1000.0), (4, 25.4), (6, 10.0), (3, None), (99, None)])
def test_units_in_millimetres(label: int, mm: float | None) -> None:
    assert unit_mm(label, parse_instances(step())) == mm


def test_the_context_of_the_shapes_is_taken_not_the_smallest_in_the_file() -> None:
    text = step(
        context(10, 11, "1.E-07", 1),  # only an assembly placement uses it: no geometry
        context(20, 21, "0.01", 1),
        SOLID,
        "#30=SHAPE_REPRESENTATION('',(#80),#10);\n",
        "#31=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#90,#80),#20);\n",
    )
    contexts, declared = context_tolerances(parse_instances(text), 1.0)
    assert contexts == [ContextTolerance("#20", 0.01, 1)] and sorted(declared) == [1e-7, 0.01]
    assert choose_tolerance(None, contexts, declared, 100.0) == (0.01, "declared by the context #20 of the shapes")


@pytest.mark.parametrize(
    ("unit", "value", "reader_mm", "expected"),
    [
        (2, "5.E-06", 1000.0, 5e-6),  # a metre file read in metres
        (2, "5.E-06", 1.0, 5e-3),  # read in millimetres
        (4, "1.E-04", 25.4, 1e-4),
        (1, "0.0254", 25.4, 0.001),  # an uncertainty in mm for an inch reader
        (6, "1.E-3", None, 1e-3),  # the reader's unit unknown: as written
    ],
)
def test_the_uncertainty_is_converted_to_the_reader_unit(unit: int, value: str, reader_mm: float | None, expected: float) -> None:
    text = step(context(20, 21, value, unit), SOLID, "#31=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#90),#20);\n")
    ((found,), _) = context_tolerances(parse_instances(text), reader_mm)
    assert abs(found.value - expected) <= 2 * 2.0**-52 * expected  # one multiplication and one division: 2 ulps


def test_several_geometric_contexts_take_the_largest_and_say_so() -> None:
    text = step(
        context(10, 11, "1.E-06", 1),
        context(20, 21, "1.E-05", 1),
        SOLID,
        "#30=MANIFOLD_SURFACE_SHAPE_REPRESENTATION('',(#90),#10);\n",
        "#31=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(#90),#20);\n",
        "#32=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#90),#20);\n",
    )
    contexts, declared = context_tolerances(parse_instances(text), 1.0)
    assert contexts == [ContextTolerance("#10", 1e-6, 1), ContextTolerance("#20", 1e-5, 2)]
    tolerance, source = choose_tolerance(None, contexts, declared, 1.0)
    assert tolerance == 1e-5 and "largest declared by the 2 contexts" in source and "#10: 1e-06, #20: 1e-05" in source


def test_without_a_geometric_context_the_declared_then_the_model_size() -> None:
    text = step(context(10, 11, "2.E-05", 1), "#30=SHAPE_REPRESENTATION('',(#80),#10);\n#80=AXIS2_PLACEMENT_3D('',#81,$,$);\n")
    contexts, declared = context_tolerances(parse_instances(text), 1.0)
    assert contexts == [] and declared == [2e-5]
    assert choose_tolerance(None, contexts, declared, 10.0)[0] == 2e-5
    assert choose_tolerance(None, [], [], 300.0) == (DEFAULT_RELATIVE * 300.0, "the file declares none: 1e-06 of the model size 300")
    assert choose_tolerance(0.5, contexts, declared, 10.0) == (0.5, "given")


def test_instances_keep_strings_out_and_name_their_types() -> None:
    instances = parse_instances(b"DATA;\n#7=PRODUCT('a;#9=X()','',(#8));\n#8 = ( A() B(1.) );\nENDSEC;")
    assert instances == {7: b"PRODUCT('','',(#8))", 8: b"( A() B(1.) )"}
    assert entity_types(instances) == {"#7": "PRODUCT", "#8": "A B"}
