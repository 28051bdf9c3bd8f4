doc: >
  The spatial-to-geometric constraint mapping (Zhao et al. 2022, sections 3.4 and 4.3, Fig. 16),
  written once for every shape: the paper needed one SWRL rule per shape, here the shape is a
  variable that must be equal on both sides. Also: the goal place of an action, and the complexity
  (free / narrow) of places inferred from clearances.

  Output vocabulary (all keyed by the primitive action ?a):
    goal_place(?a, ?p)                         a place the manipulated object may reach: when several holes
                                               fit, the goal is their union (the query constructor ranks them)
    goal_rank(?a, ?p, ?cost)                   the preference among the goal places, smaller first: by default
                                               topological_cost; a user's goal_preference replaces it
    topological_cost(?a, ?p, ?cost)            (fact from C++) length of the minimum-cost topological path from
                                               the object's start to the opening of hole ?p (metres)
    goal_constraint(?a, ?p, ?rel, ?e, ?v)      the geometric constraints of reaching goal place ?p (as below)
    geometric_constraint(?a, ?rel, ?e, ?v)     ?rel in {against, same_direction}; ?e is the object's
                                               own element (pointing_direction | symmetric_vector),
                                               which the planner rotates; ?v the world vec3 target
    against(?a, ?e, ?v), same_direction(?a, ?e, ?v)   the same, one predicate per relation
    passage_place(?a, ?p)                      a through hole the object fits through (not the goal): if the
                                               planner's topological path crosses it, the object crosses aligned
    passage_constraint(?a, ?p, ?rel, ?e, ?v)   the geometric constraints of crossing passage ?p, as above
    complexity(?p, free | narrow)              annotated_complexity wins over the inferred value
imports:
  - envon.yaml
  - actions.yaml

relations:
  - "narrow_relative_clearance(fraction: number)"
  - "relative_clearance(object: id, place: id, fraction: number)"
  - "min_relative_clearance(place: id, fraction: number)"
  - "goal_place(action: id, place: id)"
  - "fitting_hole(action: id, place: id)"
  - "topological_cost(action: id, place: id, cost: number)"
  - "goal_preference(action: id, place: id, cost: number)"
  - "goal_rank(action: id, place: id, cost: number)"
  - "place_constraint(action: id, place: id, relation: id, element: id, target: vec3)"
  - "goal_constraint(action: id, place: id, relation: id, element: id, target: vec3)"
  - "geometric_constraint(action: id, relation: id, element: id, target: vec3)"
  - "against(action: id, element: id, target: vec3)"
  - "same_direction(action: id, element: id, target: vec3)"
  - "object_element(action: id, element: id, current: vec3)"
  - "rejected_hole(action: id, place: id, reason: id)"
  - "mating_shape(object: id, shape: id)"
  - "hole_taken(action: id, place: id)"
  - "min_clearance(place: id, metres: number)"
  - "passage_place(action: id, place: id)"
  - "passage_constraint(action: id, place: id, relation: id, element: id, target: vec3)"

facts:
  # A place is narrow when the best-fitting movable body's radial clearance is below 15 % of that body's smallest
  # section width: relative, so a 4 mm peg and a 100 mm peg are judged alike (stock planners already fail at 10 %).
  - narrow_relative_clearance(0.15)
  - needs_pointing_direction(point_to)
  - needs_pointing_direction(shape_aligned)

rules:
  # ---- the shape an object mates by ----
  - id: mating_shape_peg
    doc: a part with pegs (a cap's spigot, a bolt's shank) goes into a hole by the shape of its pegs
    rule: mating_shape(?o, ?s) :- has_peg(?o, ?g), has_shape(?g, ?s).
  - id: mating_shape_body
    doc: a body without pegs is the prism itself
    rule: mating_shape(?o, ?s) :- has_shape(?o, ?s), not has_a_peg(?o).
  - has_a_peg(?o) :- has_peg(?o, _).

  # ---- goal place ----
  - id: candidate_hole
    doc: the holes of the reference body of an insert action
    rule: candidate_hole(?a, ?p) :- action_identity(?a, insert), reference_geometry(?a, ?b), has_space_in_container(?b, ?p).
  - id: fitting_hole
    doc: a free hole of the reference body, of the object's shape, into which the object fits
    rule: >-
      fitting_hole(?a, ?p) :- candidate_hole(?a, ?p), manipulated_object(?a, ?o),
      mating_shape(?o, ?s), has_shape(?p, ?s), radial_clearance(?o, ?p, ?c), ?c > 0, not hole_taken(?a, ?p).
  - id: goal_place_hole
    doc: insert into a body - every fitting hole (their union is the goal), unless a spatial constraint names one
    rule: goal_place(?a, ?p) :- fitting_hole(?a, ?p), not goal_named(?a).
  - id: goal_place_named
    doc: a spatial constraint whose reference is one of the fitting holes narrows the goal to that hole
    rule: goal_place(?a, ?p) :- fitting_hole(?a, ?p), spatial_constraint(?a, ?r, ?o, ?p).
  - goal_named(?a) :- fitting_hole(?a, ?p), spatial_constraint(?a, _, _, ?p).
  - id: rejected_not_named
    rule: rejected_hole(?a, ?p, not_named) :- fitting_hole(?a, ?p), goal_named(?a), not goal_place(?a, ?p).
  - id: hole_taken
    doc: a hole that already holds another body of the scene is not free
    rule: hole_taken(?a, ?p) :- manipulated_object(?a, ?o), occupies(?b, ?p), ?b != ?o.
  - id: rejected_occupied
    rule: rejected_hole(?a, ?p, occupied) :- candidate_hole(?a, ?p), hole_taken(?a, ?p).
  - id: goal_place_given
    doc: the reference geometry is itself a place
    rule: goal_place(?a, ?p) :- reference_geometry(?a, ?p), instance_of(?p, Place), not action_identity(?a, extract).
  - has_goal_place(?a) :- goal_place(?a, _).
  - id: rejected_shape
    rule: rejected_hole(?a, ?p, shape_mismatch) :- candidate_hole(?a, ?p), manipulated_object(?a, ?o), not same_shape(?o, ?p).
  - id: rejected_clearance
    rule: rejected_hole(?a, ?p, too_small) :- candidate_hole(?a, ?p), manipulated_object(?a, ?o), same_shape(?o, ?p), radial_clearance(?o, ?p, ?c), ?c <= 0.
  - id: rejected_unknown
    rule: rejected_hole(?a, ?p, no_clearance) :- candidate_hole(?a, ?p), manipulated_object(?a, ?o), same_shape(?o, ?p), not has_clearance(?o, ?p).
  - same_shape(?o, ?p) :- candidate_hole(?a, ?p), manipulated_object(?a, ?o), mating_shape(?o, ?s), has_shape(?p, ?s).
  - has_clearance(?o, ?p) :- radial_clearance(?o, ?p, _).
  - id: tried_holes
    rule: tried_holes(?a, ?l) :- ?l = list ?p { candidate_hole(?a, ?p) }.
  - has_candidate_hole(?a) :- candidate_hole(?a, _).

  # ---- preference among several goal places ----
  # The query constructor tries the goal places in goal_rank order (smallest cost first, then by name; unranked
  # places last). To prefer other holes, a user's knowledge file derives goal_preference(?a, ?p, ?cost): for an
  # action with any goal_preference, it replaces the default ranking entirely.
  - id: goal_rank_default
    doc: nearest first, by the topological cost from the object's start place
    rule: goal_rank(?a, ?p, ?c) :- goal_place(?a, ?p), topological_cost(?a, ?p, ?c), not has_goal_preference(?a).
  - id: goal_rank_preferred
    doc: a user's preference replaces the default ranking
    rule: goal_rank(?a, ?p, ?c) :- goal_place(?a, ?p), goal_preference(?a, ?p, ?c).
  - has_goal_preference(?a) :- goal_preference(?a, _, _).

  # ---- the place a spatial constraint refers to ----
  - id: constraint_place_given
    rule: constraint_place(?a, ?o, ?p) :- spatial_constraint(?a, ?r, ?o, ?p), instance_of(?p, Place).
  - id: constraint_place_goal
    doc: a constraint relative to a body refers to the action's goal place inside that body
    rule: >-
      constraint_place(?a, ?o, ?p) :- spatial_constraint(?a, ?r, ?o, ?b), not instance_of(?b, Place),
      goal_place(?a, ?p), hole_of(?p, ?b).

  # ---- PointTo(O, B): O's pointing direction against the opening direction of the place / of B ----
  - id: point_to_place
    rule: >-
      place_constraint(?a, ?p, against, pointing_direction, ?v) :- spatial_constraint(?a, point_to, ?o, ?b),
      has_pointing_direction(?o, _), constraint_place(?a, ?o, ?p), has_opening_direction(?p, ?v).
  - id: point_to_body
    doc: no place with an opening direction - use the reference body's own opening direction
    rule: >-
      geometric_constraint(?a, against, pointing_direction, ?v) :- spatial_constraint(?a, point_to, ?o, ?b),
      has_pointing_direction(?o, _), not place_has_opening(?a, ?o), has_opening_direction(?b, ?v).
  - place_has_opening(?a, ?o) :- constraint_place(?a, ?o, ?p), has_opening_direction(?p, _).

  # ---- ShapeAligned(O, B), Fig. 16 written once for all shapes ----
  - id: shape_aligned_against
    doc: the object's pointing direction against the place's opening direction (Vector1 Against Vector2)
    rule: >-
      place_constraint(?a, ?p, against, pointing_direction, ?v) :- spatial_constraint(?a, shape_aligned, ?o, ?b),
      constraint_place(?a, ?o, ?p), mating_shape(?o, ?s), has_shape(?p, ?s),
      has_pointing_direction(?o, _), has_opening_direction(?p, ?v).
  - id: shape_aligned_same_direction
    doc: the symmetric vectors in the same direction (Vector3 SameDirection Vector4); fixes the rotation about the axis
    rule: >-
      place_constraint(?a, ?p, same_direction, symmetric_vector, ?w) :- spatial_constraint(?a, shape_aligned, ?o, ?b),
      constraint_place(?a, ?o, ?p), mating_shape(?o, ?s), has_shape(?p, ?s),
      has_symmetric_vector(?o, _), has_symmetric_vector(?p, ?w).
  - id: geometric_from_place
    doc: the constraints relative to a place, for the action
    rule: geometric_constraint(?a, ?r, ?e, ?v) :- place_constraint(?a, ?p, ?r, ?e, ?v).
  # ---- the constraints of each goal place: its own, plus those that do not depend on which goal is reached ----
  - id: goal_constraint_own
    rule: goal_constraint(?a, ?p, ?r, ?e, ?v) :- goal_place(?a, ?p), place_constraint(?a, ?p, ?r, ?e, ?v).
  - id: goal_constraint_shared
    rule: >-
      goal_constraint(?a, ?p, ?r, ?e, ?v) :- goal_place(?a, ?p), geometric_constraint(?a, ?r, ?e, ?v),
      not goal_specific_constraint(?a, ?r, ?e, ?v).
  - goal_specific_constraint(?a, ?r, ?e, ?v) :- place_constraint(?a, ?q, ?r, ?e, ?v), goal_place(?a, ?q).
  # ---- passages: a place the object must pass through constrains it as the goal does ----
  - id: passage_place
    doc: a through hole, other than the goal place, whose section the object's section fits at some roll
    rule: >-
      passage_place(?a, ?p) :- action_identity(?a, insert), manipulated_object(?a, ?o), through_hole(?p),
      section_clearance(?o, ?p, ?c), ?c > 0, not goal_place(?a, ?p), not hole_taken(?a, ?p).
  - id: passage_against
    doc: >-
      crossing a hole is a motion along its axis: the object's pointing direction against the opening it enters
      (the opening direction points out of the top opening; entering through the bottom one, the planner reverses it)
    rule: >-
      passage_constraint(?a, ?p, against, pointing_direction, ?v) :- passage_place(?a, ?p),
      manipulated_object(?a, ?o), has_pointing_direction(?o, _), has_opening_direction(?p, ?v).
  - id: passage_same_direction
    doc: a passage of the object's own shape also fixes the roll, as ShapeAligned does for the goal
    rule: >-
      passage_constraint(?a, ?p, same_direction, symmetric_vector, ?w) :- passage_place(?a, ?p),
      manipulated_object(?a, ?o), mating_shape(?o, ?s), has_shape(?p, ?s),
      has_symmetric_vector(?o, _), has_symmetric_vector(?p, ?w).
  - against(?a, ?e, ?v) :- geometric_constraint(?a, against, ?e, ?v).
  - same_direction(?a, ?e, ?v) :- geometric_constraint(?a, same_direction, ?e, ?v).
  - id: object_pointing
    doc: the current world vector of each constrained object element
    rule: object_element(?a, pointing_direction, ?u) :- geometric_constraint(?a, ?r, pointing_direction, _), manipulated_object(?a, ?o), has_pointing_direction(?o, ?u).
  - id: object_symmetric
    rule: object_element(?a, symmetric_vector, ?u) :- geometric_constraint(?a, ?r, symmetric_vector, _), manipulated_object(?a, ?o), has_symmetric_vector(?o, ?u).
  - ppqd_goal_place(?a, ?p) :- ppqd_object(?a, ?o), goal_place(?a, ?p).

  # ---- complexity of places ----
  - id: min_clearance
    doc: the smallest positive radial clearance of any movable body into the place
    rule: min_clearance(?p, ?m) :- ?m = min ?c { radial_clearance(?o, ?p, ?c), has_mobility(?o, movable), ?c > 0 }.
  - id: relative_clearance
    doc: the radial clearance as a fraction of the object's smallest section width
    rule: relative_clearance(?o, ?p, ?r) :- radial_clearance(?o, ?p, ?c), section_width(?o, ?w), ?w > 0, ?r = ?c / ?w.
  - id: min_relative_clearance
    rule: min_relative_clearance(?p, ?m) :- ?m = min ?r { relative_clearance(?o, ?p, ?r), has_mobility(?o, movable), ?r > 0 }.
  - id: narrow_by_clearance
    rule: narrow_by_clearance(?p) :- min_relative_clearance(?p, ?m), narrow_relative_clearance(?t), ?m < ?t.
  - id: inferred_narrow
    rule: inferred_complexity(?p, narrow) :- narrow_by_clearance(?p).
  - id: inferred_free
    rule: inferred_complexity(?p, free) :- instance_of(?p, Area), not narrow_by_clearance(?p).
  - id: complexity_annotated
    rule: complexity(?p, ?c) :- annotated_complexity(?p, ?c).
  - id: complexity_inferred
    rule: complexity(?p, ?c) :- inferred_complexity(?p, ?c), not has_annotated_complexity(?p).
  - has_annotated_complexity(?p) :- annotated_complexity(?p, _).
  - goal_count(?a, ?n) :- ?n = count { goal_place(?a, ?p) }.
  - goal_list(?a, ?l) :- ?l = list ?p { goal_place(?a, ?p) }.
  - has_pointing(?o) :- has_pointing_direction(?o, _).

constraints:
  - id: insert_without_goal_place
    severity: error
    message: "insert {?o} into {?b}: no hole of {?b} fits {?o} (tried {?tried})"
    deny: "action_identity(?a, insert), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_goal_place(?a), tried_holes(?a, ?tried)"
  - id: insert_into_body_without_hole
    severity: error
    message: "insert {?o} into {?b}: {?b} is not a place and has no hole (has_space_in_container)"
    deny: "action_identity(?a, insert), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_goal_place(?a), not has_candidate_hole(?a)"
  - id: rejected_hole
    severity: warning
    message: "insert {?o}: hole {?p} of {?b} rejected ({?why})"
    deny: "action_identity(?a, insert), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_goal_place(?a), rejected_hole(?a, ?p, ?why)"
  - id: several_goal_places
    severity: warning
    message: "action {?a}: several goal places fit ({?l}); the goal is their union, tried in goal_rank order (several_goals: refuse in the action refuses instead)"
    deny: "goal_count(?a, ?n), ?n > 1, goal_list(?a, ?l)"
  - id: constraint_without_pointing_direction
    severity: warning
    message: "action {?a}: {?r} constrains {?o}, which has no pointing direction; no Against constraint is derived"
    deny: "spatial_constraint(?a, ?r, ?o, ?b), needs_pointing_direction(?r), not has_pointing(?o)"

queries:
  - goal_place(?action, ?place)
  - goal_rank(?action, ?place, ?cost)
  - geometric_constraint(?action, ?relation, ?element, ?target)
