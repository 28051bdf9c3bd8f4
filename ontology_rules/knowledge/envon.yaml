doc: >
  ENVOn, the 3D environment ontology (Zhao et al. 2022, sections 3.1 and 3.3, Table 1, Fig. 3):
  rigid bodies with their semantic attributes and named geometric elements, and the free space
  as places (regions, e.g. the inside of a hole) connected by borders (e.g. a hole's opening).
  Geometric elements (Point3D, Axis3D, Vector3D) are vec3 values in world coordinates (metres).
  Class membership is instance_of(?x, Class); properties are binary predicates.

relations:
  # semantic layer of rigid bodies (emitted by the environment)
  - "has_shape(thing: id, shape: id)"         # cylinder, cuboid, triangular_prism, pentagonal_prism, hexagonal_prism, prism_N, polygon_prism, cone, mesh
  - "has_colour(body: id, colour: id)"
  - "has_function(body: id, function: id)"
  - "has_mobility(body: id, mobility: id)"    # fixed | movable
  # named geometric elements (world coordinates)
  - "has_origin(thing: id, point: vec3)"              # Point3D; for a hole: centre of its bottom / inner end
  - "has_central_axis(thing: id, axis: vec3)"         # Axis3D direction
  - "has_pointing_direction(thing: id, direction: vec3)"
  - "has_opening_direction(thing: id, direction: vec3)"  # for a hole: pointing out through its opening
  - "has_symmetric_vector(thing: id, direction: vec3)"
  # topological layer of the free space
  - "default_place(place: id)"
  - "connects(border: id, place_a: id, place_b: id)"
  - "has_center(border: id, point: vec3)"
  - "annotated_complexity(place: id, complexity: id)"  # free | narrow, when the scene says so
  - "has_congestion(place: id, congestion: id)"
  # geometric facts computed by the environment
  - "radial_clearance(object: id, place: id, clearance: number)"  # metres, negative = does not fit; same shape only
  - "section_clearance(object: id, place: id, clearance: number)" # the same for any shapes: the object's section in the hole's, best roll
  - "through_hole(place: id)"                                      # a hole open at both ends
  - "occupies(body: id, place: id)"                                # a body of the scene lies (partly) inside a hole
  - "section_width(object: id, metres: number)"                     # smallest caliper width of a prism-like body's section
  # the pegs of a part (a cap's spigot, a bolt's shank): elements of the part with their own shape
  - "has_peg(part: id, peg: id)"
  - "peg_of(peg: id, part: id)"
  - "peg_length(peg: id, metres: number)"                          # from its tip to its base (a shoulder, or the body's end)
  - "on_shoulder(peg: id)"                                         # the part is wider behind the peg's base

classes:
  RigidBody:
    doc: A solid object of the scene (geometric layer = mesh or parametric solid).
    restrictions:
      # Table 1 says "exactly 1"; a scene may leave an attribute out, so only duplicates are errors
      - {property: has_shape, max: 1}
      - {property: has_colour, max: 1, severity: warning}
      - {property: has_function, max: 1, severity: warning}
      - {property: has_mobility, exactly: 1, severity: warning}
  ShapedObject:
    subclass_of: RigidBody
    restrictions:
      - {property: has_shape, exactly: 1, severity: warning}
  FunctionalObject:
    subclass_of: RigidBody
    restrictions:
      - {property: has_function, exactly: 1, severity: warning}
  Container:
    doc: >
      A body with space inside it. Table 1 says "hasSpaceInContainer exactly 1 Hole"; a shape
      sorter has several holes, so ENVOn here requires at least one.
    subclass_of: [ShapedObject]
    restrictions:
      - has_space_in_container min 1 Hole
  MovableObject:
    subclass_of: RigidBody
  FixedObject:
    subclass_of: RigidBody
  Area:
    doc: A bounded volume of the 3D free space.
    restrictions:
      - complexity exactly 1
      - {property: has_congestion, max: 1, severity: warning}
  Place:
    doc: A region of free space, a node of the topological graph.
    subclass_of: Area
  Hole:
    doc: The inside of a hole of a body (Table 1).
    subclass_of: Place
    restrictions:
      - has_central_axis exactly 1
      - {property: has_opening_direction, exactly: 1}
      - {property: hole_of, exactly: 1}
  PegFeature:
    doc: >
      A prismatic protrusion of a movable part that goes into a hole (a spigot, a shank, a pin), declared
      or detected in its mesh (`pegs:`); its facts are keyed by PART_PEG. (A body of class Peg is a part.)
    restrictions:
      - {property: peg_of, exactly: 1}
      - {property: has_shape, exactly: 1}
  Border:
    doc: Where two places meet, an edge of the topological graph.
    restrictions:
      - {property: has_center, max: 1}
  Opening:
    doc: The border through which a hole is entered (Table 1).
    subclass_of: Border
    restrictions:
      - has_opening_direction exactly 1
  Point3D:
    doc: A point; represented by vec3 values, e.g. has_origin(?x, [0, 0, 0.1]).
  Axis3D:
    doc: A line direction; represented by vec3 values (has_central_axis).
  Vector3D:
    doc: A direction; represented by vec3 values (pointing, opening, symmetric vectors).
  Shape:
  Colour:
  Function:
  ObjectMobility:
  EnvironmentComplexity:
  EnvironmentCongestion:

properties:
  has_space_in_container:
    doc: body -> hole place inside it
    domain: RigidBody
    range: Hole
    inverse: hole_of
  has_opening:
    doc: body -> the opening border of its hole
    domain: RigidBody
    range: Opening
  complexity:
    doc: place -> free | narrow (annotated, else inferred by mapping.yaml)
    domain: Area
    range: EnvironmentComplexity
  adjacent:
    doc: two places that share a border
    symmetric: true

facts:
  - instance_of(fixed, ObjectMobility)
  - instance_of(movable, ObjectMobility)
  - instance_of(free, EnvironmentComplexity)
  - instance_of(narrow, EnvironmentComplexity)
  - instance_of(cylinder, Shape)
  - instance_of(cuboid, Shape)
  - instance_of(triangular_prism, Shape)
  - instance_of(pentagonal_prism, Shape)
  - instance_of(hexagonal_prism, Shape)
  - instance_of(polygon_prism, Shape)
  - instance_of(cone, Shape)
  - instance_of(mesh, Shape)

rules:
  - id: shaped_object
    rule: instance_of(?x, ShapedObject) :- instance_of(?x, RigidBody), has_shape(?x, _).
  - id: functional_object
    rule: instance_of(?x, FunctionalObject) :- instance_of(?x, RigidBody), has_function(?x, _).
  - id: container
    rule: instance_of(?x, Container) :- instance_of(?x, RigidBody), has_space_in_container(?x, _).
  - id: movable_object
    rule: instance_of(?x, MovableObject) :- instance_of(?x, RigidBody), has_mobility(?x, movable).
  - id: fixed_object
    rule: instance_of(?x, FixedObject) :- instance_of(?x, RigidBody), has_mobility(?x, fixed).
  - id: shape_individual
    doc: every shape used (prism_N included) is a Shape
    rule: instance_of(?s, Shape) :- has_shape(_, ?s).
  - id: colour_individual
    rule: instance_of(?c, Colour) :- has_colour(_, ?c).
  - id: function_individual
    rule: instance_of(?f, Function) :- has_function(_, ?f).
  - id: congestion_individual
    rule: instance_of(?c, EnvironmentCongestion) :- has_congestion(_, ?c).
  - id: adjacent_places
    rule: adjacent(?a, ?b) :- connects(?d, ?a, ?b).
  - id: border_of_place
    rule: border_of(?d, ?p) :- connects(?d, ?p, _).
  - id: border_of_place2
    rule: border_of(?d, ?p) :- connects(?d, _, ?p).

queries:
  - id: fig10_container_place_of_penbox
    doc: The SPARQL query of Fig. 10 ("find the right place to insert Pen1", i.e. the container place of Penbox1), for every Penbox of the scene (the paper's has one, penbox1).
    query: "instance_of(?reference_geometry, Penbox), has_space_in_container(?reference_geometry, ?container_place), instance_of(?container_place, Place)"
