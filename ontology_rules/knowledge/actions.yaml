doc: >
  The action-specific knowledge ontology (Zhao et al. 2022, section 3.2, Fig. 4): primitive action
  specifications, path planning query descriptions, and the spatial relations (topological,
  orientation, geometric) used as constraints. Relations are lowercase symbols; relation_label
  gives the paper's names.
imports:
  - envon.yaml

relations:
  - "action_identity(action: id, identity: id)"        # insert | put
  - "manipulated_object(action: id, object: id)"
  - "reference_geometry(action: id, geometry: id)"     # a rigid body or a place
  - "spatial_constraint(action: id, relation: id, target: id, reference: id)"  # e.g. (a1, point_to, pen1, penbox1)
  - "relation_label(relation: id, label: string)"

classes:
  PrimitiveActionSpecification:
    doc: What a task plan asks for (identity, manipulated object, reference geometry, spatial constraints).
  PrimitiveAction:
    subclass_of: PrimitiveActionSpecification
    restrictions:
      - action_identity exactly 1
      - manipulated_object exactly 1
      - reference_geometry exactly 1
  PrimitiveActionIdentity:
  PathPlanningQueryDescription:
    doc: >
      The query a primitive action induces (manipulated object, goal configuration region =
      goal place, geometric constraints); keyed by the action: ppqd_object, goal_place,
      geometric_constraint.
  SpatialRelation:
  TopologicalRelation:
    subclass_of: SpatialRelation
  OrientationRelation:
    subclass_of: SpatialRelation
  GeometricRelation:
    subclass_of: SpatialRelation
  SpatialConstraint:
    doc: A spatial relation between two geometries (bodies or places).
  GeometricConstraint:
    doc: A spatial relation between two geometric elements (vectors, axes, points).

properties:
  manipulated_object:
    domain: PrimitiveAction
    range: RigidBody
  action_identity:
    domain: PrimitiveAction
    range: PrimitiveActionIdentity

facts:
  - instance_of(insert, PrimitiveActionIdentity)
  - instance_of(put, PrimitiveActionIdentity)
  # topological relations
  - instance_of(disjoint, TopologicalRelation)
  - instance_of(touch, TopologicalRelation)
  - instance_of(overlap, TopologicalRelation)
  - instance_of(inside, TopologicalRelation)
  - instance_of(equal, TopologicalRelation)
  # orientation relations
  - instance_of(top, OrientationRelation)
  - instance_of(down, OrientationRelation)
  - instance_of(front, OrientationRelation)
  - instance_of(back, OrientationRelation)
  - instance_of(left, OrientationRelation)
  - instance_of(right, OrientationRelation)
  - instance_of(point_to, OrientationRelation)
  - instance_of(shape_aligned, OrientationRelation)
  # geometric relations
  - instance_of(coplanar, GeometricRelation)
  - instance_of(perpendicular, GeometricRelation)
  - instance_of(offset, GeometricRelation)
  - instance_of(collinear, GeometricRelation)
  - instance_of(against, GeometricRelation)
  - instance_of(parallel, GeometricRelation)
  - instance_of(same_direction, GeometricRelation)
  - relation_label(disjoint, "Disjoint")
  - relation_label(touch, "Touch")
  - relation_label(overlap, "Overlap")
  - relation_label(inside, "Inside")
  - relation_label(equal, "Equal")
  - relation_label(top, "Top")
  - relation_label(down, "Down")
  - relation_label(front, "Front")
  - relation_label(back, "Back")
  - relation_label(left, "Left")
  - relation_label(right, "Right")
  - relation_label(point_to, "PointTo")
  - relation_label(shape_aligned, "ShapeAligned")
  - relation_label(coplanar, "Coplanar")
  - relation_label(perpendicular, "Perpendicular")
  - relation_label(offset, "Offset")
  - relation_label(collinear, "Collinear")
  - relation_label(against, "Against")
  - relation_label(parallel, "Parallel")
  - relation_label(same_direction, "SameDirection")

rules:
  - id: ppqd
    doc: every primitive action induces a path planning query description, keyed by the action
    rule: ppqd_object(?a, ?o) :- instance_of(?a, PrimitiveAction), manipulated_object(?a, ?o).

constraints:
  - id: unknown_spatial_relation
    severity: error
    message: "action {?a}: unknown spatial relation {?r} (known: the instances of SpatialRelation in actions.yaml)"
    deny: "spatial_constraint(?a, ?r, ?x, ?y), not instance_of(?r, SpatialRelation)"
  - id: reference_geometry_kind
    severity: error
    message: "action {?a}: reference geometry {?g} is neither a RigidBody nor a Place"
    deny: "reference_geometry(?a, ?g), not instance_of(?g, RigidBody), not instance_of(?g, Place)"
