#!/usr/bin/env python3
"""Writes the bad-model corpus tests/bad_inputs/models/*.osim and its expected.tsv.

Each case is derived from a valid fixture (tests/data/fixtures/pendulum*.osim) by exact text
substitutions. The expected line is found independently of gaitapp: it is the line of the
`blame` text in the derived file (the element the error should point at). The fragment is
the part of the message a user must see. Run from the repository root:

    python3 tools/make_bad_inputs.py
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bad_corpus import Corpus, sub  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIX = os.path.join(ROOT, "tests", "data", "fixtures")
OUT = os.path.join(ROOT, "tests", "bad_inputs", "models")

PIN = open(os.path.join(FIX, "pendulum.osim")).read()
CUSTOM = open(os.path.join(FIX, "pendulum_custom.osim")).read()

P2 = """<PathPoint name="flexor-P2">
									<socket_parent_frame>/bodyset/bob</socket_parent_frame>
									<location>0.05 -0.3 0</location>
								</PathPoint>"""

# A second body and the joint that hangs it from bob; NAME/COORD are filled per case.
BODY2 = """</Body>
				<Body name="bob2">
					<mass>1</mass>
					<mass_center>0 -0.2 0</mass_center>
					<inertia>0.01 0.005 0.01 0 0 0</inertia>
				</Body>"""
JOINT2 = """</PinJoint>
				<PinJoint name="NAME">
					<socket_parent_frame>/bodyset/bob</socket_parent_frame>
					<socket_child_frame>/bodyset/bob2</socket_child_frame>
					<coordinates>
						<Coordinate name="COORD">
							<range>-1 1</range>
						</Coordinate>
					</coordinates>
				</PinJoint>"""


def second_joint(name, coord):
    return sub(PIN, ("</Body>", BODY2), ("</PinJoint>", JOINT2.replace("NAME", name).replace("COORD", coord)))


CORPUS = Corpus()
case = CORPUS.case


lines = PIN.splitlines(keepends=True)
case("truncated.osim", "".join(lines[:40]), '<PhysicalOffsetFrame name="bob_offset">',
     "malformed XML: an element opened here is never closed")
case("not_opensim_document.osim",
     sub(PIN, ('<OpenSimDocument Version="40000">', '<OpenSimModel Version="40000">'),
         ("</OpenSimDocument>", "</OpenSimModel>")),
     "<OpenSimModel", "not an OpenSim document")
case("old_version.osim", sub(PIN, ('Version="40000"', 'Version="10500"')), "<OpenSimDocument",
     "version 10500 is not supported")
case("missing_model.osim",
     '<?xml version="1.0" encoding="UTF-8" ?>\n<OpenSimDocument Version="40000">\n</OpenSimDocument>\n',
     "<OpenSimDocument", "missing <Model> in OpenSimDocument")
case("unknown_model_element.osim",
     sub(PIN, ("<force_units>N</force_units>", "<force_units>N</force_units>\n\t\t<Bogus>1</Bogus>")),
     "<Bogus>", "<Bogus>: unknown element in <Model>")
case("joint_missing_body.osim",
     sub(PIN, ("<socket_parent>/bodyset/bob</socket_parent>", "<socket_parent>/bodyset/rod</socket_parent>")),
     "/bodyset/rod", "names a missing body 'rod'")
case("joint_child_missing_body.osim",
     sub(PIN, ("<socket_child_frame>bob_offset</socket_child_frame>",
               "<socket_child_frame>/bodyset/rod</socket_child_frame>")),
     "/bodyset/rod", "names a missing body 'rod'")
case("unknown_joint_type.osim",
     sub(PIN, ('<PinJoint name="pivot">', '<HingeJoint name="pivot">'), ("</PinJoint>", "</HingeJoint>")),
     "<HingeJoint", "unknown joint type 'HingeJoint'")
case("joint_coordinate_count.osim",
     sub(PIN, ("</Coordinate>", '</Coordinate>\n\t\t\t\t\t\t<Coordinate name="phi" />')),
     '<PinJoint name="pivot">', "PinJoint 'pivot' expects 1 coordinates, got 2")
case("unknown_function_type.osim",
     sub(CUSTOM, ('<SimmSpline name="function">', '<FooSpline name="function">'),
         ("</SimmSpline>", "</FooSpline>")),
     "<FooSpline", "unknown function type 'FooSpline'")
case("nan_mass.osim", sub(PIN, ("<mass>2</mass>", "<mass>NaN</mass>")), "<mass>NaN",
     "expected a finite number, got 'NaN'")
case("negative_mass.osim", sub(PIN, ("<mass>2</mass>", "<mass>-2</mass>")), "<mass>-2",
     "body 'bob' has negative mass")
case("inertia_not_positive.osim",
     sub(PIN, ("<inertia>0.05 0.01 0.05 0 0 0</inertia>", "<inertia>0.05 0.01 0.05 0.2 0 0</inertia>")),
     "<inertia>", "body 'bob' has an inertia that is not positive semi-definite")
case("inertia_count.osim", sub(PIN, ("<inertia>0.05 0.01 0.05 0 0 0</inertia>", "<inertia>0.05 0.01</inertia>")),
     "<inertia>", "expected 6 inertia values (xx yy zz xy xz yz), got 2")
case("non_numeric_location.osim", sub(PIN, ("<location>0.1 0.9 0</location>", "<location>0.1 abc 0</location>")),
     "abc", "expected a number, got 'abc'")
case("duplicate_body.osim", sub(PIN, ("</Body>", '</Body>\n\t\t\t\t<Body name="bob">\n\t\t\t\t\t<mass>1</mass>\n\t\t\t\t</Body>')),
     '<Body name="bob">', "duplicate body name 'bob'", occurrence=2)
case("duplicate_joint.osim", second_joint("pivot", "phi"), '<PinJoint name="pivot">',
     "duplicate joint name 'pivot'", occurrence=2)
case("duplicate_coordinate.osim", second_joint("hinge", "theta"), '<Coordinate name="theta">',
     "duplicate coordinate name 'theta'", occurrence=2)
case("duplicate_muscle.osim",
     sub(PIN, ("</Thelen2003Muscle>", "</Thelen2003Muscle>\n" + PIN[PIN.index("\t\t\t\t<Thelen2003Muscle"):PIN.index("</Thelen2003Muscle>")] + "</Thelen2003Muscle>")),
     '<Thelen2003Muscle name="flexor">', "duplicate force name 'flexor'", occurrence=2)
case("body_not_connected.osim", sub(PIN, ("</Body>", BODY2)), '<Body name="bob2">',
     "body 'bob2' is not connected by any joint")
case("coordinate_range_reversed.osim", sub(PIN, ("<range>-1.5 1.5</range>", "<range>1.5 -1.5</range>")),
     "<range>", "coordinate 'theta' has range min 1.5 > max -1.5")
case("one_point_path.osim", sub(PIN, ("\n\t\t\t\t\t\t\t\t" + P2, "")), "<GeometryPath",
     "muscle 'flexor' has a path with 1 point(s); at least 2 are needed")
case("spline_unsorted_x.osim", sub(CUSTOM, ("<x>-1.5 -0.5 0 0.5 1.5</x>", "<x>-1.5 0.5 0 -0.5 1.5</x>")),
     "<SimmSpline", "x must be strictly increasing")
case("spline_size_mismatch.osim", sub(CUSTOM, ("<y>0.02 0.005 0 0.005 0.02</y>", "<y>0.02 0.005 0 0.005</y>")),
     "<SimmSpline", "x and y must have the same size: x has 5 values, y has 4")
case("transform_axis_foreign_coordinate.osim",
     sub(CUSTOM, ("<coordinates>theta</coordinates>\n\t\t\t\t\t\t\t<axis>0 1 0</axis>",
                  "<coordinates>phi</coordinates>\n\t\t\t\t\t\t\t<axis>0 1 0</axis>")),
     "<coordinates>phi", "TransformAxis uses coordinate 'phi' that joint 'pivot' does not own")
case("unknown_muscle_type.osim",
     sub(PIN, ('<Thelen2003Muscle name="flexor">', '<FooMuscle name="flexor">'),
         ("</Thelen2003Muscle>", "</FooMuscle>")),
     "<FooMuscle", "unknown muscle model 'FooMuscle'; registered: Thelen2003Muscle")
case("unknown_path_point_type.osim",
     sub(PIN, (P2, P2.replace("<PathPoint ", "<ViaPoint ").replace("</PathPoint>", "</ViaPoint>"))),
     "<ViaPoint", "unknown path point type 'ViaPoint' in muscle 'flexor'")
case("conditional_point_missing_coordinate.osim",
     sub(PIN, (P2, """<ConditionalPathPoint name="flexor-P2">
									<socket_parent_frame>/bodyset/bob</socket_parent_frame>
									<location>0.05 -0.3 0</location>
									<socket_coordinate>/jointset/pivot/phi</socket_coordinate>
									<range>-1 1</range>
								</ConditionalPathPoint>""")),
     "<ConditionalPathPoint", "ConditionalPathPoint 'flexor-P2' names a missing coordinate 'phi'")
case("moving_point_missing_coordinate.osim",
     sub(PIN, (P2, """<MovingPathPoint name="flexor-P2">
									<socket_parent_frame>/bodyset/bob</socket_parent_frame>
									<x_location>
										<SimmSpline name="function">
											<x>-1 0 1</x>
											<y>0.04 0.05 0.06</y>
										</SimmSpline>
									</x_location>
									<socket_x_coordinate>/jointset/pivot/phi</socket_x_coordinate>
								</MovingPathPoint>""")),
     "<MovingPathPoint", "MovingPathPoint 'flexor-P2' names a missing coordinate 'phi'")
case("path_point_missing_frame.osim",
     sub(PIN, ("<socket_parent_frame>/bodyset/bob</socket_parent_frame>",
               "<socket_parent_frame>/bodyset/rod</socket_parent_frame>")),
     "/bodyset/rod", "frame '/bodyset/rod' names a missing body 'rod'")
case("wrap_object_missing.osim",
     sub(PIN, ("<PathWrapSet>\n\t\t\t\t\t\t\t<objects />",
               "<PathWrapSet>\n\t\t\t\t\t\t\t<objects>\n\t\t\t\t\t\t\t\t<PathWrap name=\"flexor_wrap\">"
               "\n\t\t\t\t\t\t\t\t\t<wrap_object>drum</wrap_object>\n\t\t\t\t\t\t\t\t</PathWrap>"
               "\n\t\t\t\t\t\t\t</objects>")),
     '<PathWrap name="flexor_wrap">', "PathWrap of muscle 'flexor' names a missing wrap object 'drum'")
case("zero_max_isometric_force.osim",
     sub(PIN, ("<max_isometric_force>500</max_isometric_force>", "<max_isometric_force>0</max_isometric_force>")),
     "<max_isometric_force>", "max_isometric_force must be in (0, inf], got 0")
case("pennation_too_large.osim",
     sub(PIN, ("<pennation_angle_at_optimal>0.1</pennation_angle_at_optimal>",
               "<pennation_angle_at_optimal>1.6</pennation_angle_at_optimal>")),
     "<pennation_angle_at_optimal>", "pennation_angle_at_optimal must be in [0, 1.5707963")
case("massless_body_with_inertia.osim", sub(PIN, ("<mass>2</mass>", "<mass>0</mass>")), "<inertia>",
     "body 'bob' has zero mass but a non-zero inertia")
case("parallel_rotation_axes.osim",
     sub(CUSTOM, ("<coordinates />\n\t\t\t\t\t\t\t<axis>0 1 0</axis>", "<coordinates>theta</coordinates>\n\t\t\t\t\t\t\t<axis>0 0 -2</axis>")),
     '<TransformAxis name="rotation2">', "CustomJoint 'pivot': the rotation1 and rotation2 axes are parallel")
case("empty.osim", "", 1, "empty")
garbage = bytes(random.Random(2004).randrange(256) for _ in range(512))
case("binary_garbage.osim", garbage, 1, "malformed XML")


def main():
    CORPUS.write(OUT)


if __name__ == "__main__":
    main()
