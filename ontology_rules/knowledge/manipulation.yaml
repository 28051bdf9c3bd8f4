doc: >
  The primitive actions of whole tasks besides insert (docs/tasks.md): extract (out of the hole the object is in,
  along the hole's axis), put (into a region place, resting on its floor or anywhere in it) and move (to a pose or
  into a place, through whatever narrow passages lie on the way). The output vocabulary is mapping.yaml's
  (goal_place, goal_constraint, passage_place, passage_constraint), so the query constructor and every strategy
  treat these actions as they treat an insertion.

  Facts the query layer computes (C++), besides the scene's:
    top_opening(?h, ?b)                the border at the top opening of hole place ?h
    region_size(?p, ?x, ?y, ?z)        the size of box place ?p, in its own frame (metres)
    region_up(?p, ?v)                  the +z of box place ?p (world): "up" for a put
    put_extent(?a, ?width, ?height)    the object of put ?a as it is to stand: footprint diameter, height
    put_kept_extent(?a, ?x, ?y, ?h)    the same, turned about the vertical the way that fits the box best
    upright(?a)                        put ?a asks for the object's pointing direction down
imports:
  - envon.yaml
  - actions.yaml
  - mapping.yaml

relations:
  - "top_opening(hole: id, border: id)"
  - "region_size(place: id, x: number, y: number, z: number)"
  - "region_up(place: id, up: vec3)"
  - "put_extent(action: id, width: number, height: number)"
  - "put_kept_extent(action: id, x: number, y: number, height: number)"
  - "upright(action: id)"
  - "extracted_from(action: id, hole: id)"
  - "rejected_region(action: id, place: id, reason: id)"

facts:
  - instance_of(extract, PrimitiveActionIdentity)
  - instance_of(move, PrimitiveActionIdentity)
  - moves_through(move)
  - moves_through(put)

rules:
  # ---- extract: out of the hole the object is in ----
  - id: extracted_from_body
    doc: the hole of the reference body that the object occupies (any body in a hole occupies it)
    rule: >-
      extracted_from(?a, ?h) :- action_identity(?a, extract), manipulated_object(?a, ?o), reference_geometry(?a, ?b),
      hole_of(?h, ?b), occupies(?o, ?h).
  - id: extracted_from_hole
    doc: the reference is the hole place itself
    rule: >-
      extracted_from(?a, ?h) :- action_identity(?a, extract), manipulated_object(?a, ?o), reference_geometry(?a, ?h),
      instance_of(?h, Hole), occupies(?o, ?h).
  - id: extracted_from_shaft
    doc: the shaft place of the reference shaft that the object sits around (the reverse of a mount)
    rule: >-
      extracted_from(?a, ?p) :- action_identity(?a, extract), manipulated_object(?a, ?o), reference_geometry(?a, ?b),
      shaft_of(?p, ?b), occupies(?o, ?p).
  - id: extracted_from_shaft_place
    doc: the reference is the shaft place itself
    rule: >-
      extracted_from(?a, ?p) :- action_identity(?a, extract), manipulated_object(?a, ?o), reference_geometry(?a, ?p),
      instance_of(?p, ShaftPlace), occupies(?o, ?p).
  - has_extracted_from(?a) :- extracted_from(?a, _).
  - id: extract_goal_place
    doc: the place beyond the hole's top opening, the way the object came in
    rule: goal_place(?a, ?p) :- extracted_from(?a, ?h), top_opening(?h, ?b), connects(?b, ?h, ?p).
  - id: extract_goal_place_reversed
    rule: goal_place(?a, ?p) :- extracted_from(?a, ?h), top_opening(?h, ?b), connects(?b, ?p, ?h).
  - id: extract_against
    doc: withdrawing along the hole's axis keeps the pointing direction against the hole's opening direction
    rule: >-
      goal_constraint(?a, ?p, against, pointing_direction, ?v) :- extracted_from(?a, ?h), goal_place(?a, ?p),
      manipulated_object(?a, ?o), has_pointing_direction(?o, _), has_opening_direction(?h, ?v).
  - id: extract_same_direction
    doc: and the roll it has in the hole (its symmetric vector where it is now)
    rule: >-
      goal_constraint(?a, ?p, same_direction, symmetric_vector, ?u) :- extracted_from(?a, ?h), goal_place(?a, ?p),
      manipulated_object(?a, ?o), has_symmetric_vector(?o, ?u).

  # ---- put: into a box place ----
  - has_region_size(?p) :- region_size(?p, _, _, _).
  - id: put_not_a_region
    rule: rejected_region(?a, ?p, not_a_box_place) :- action_identity(?a, put), goal_place(?a, ?p), not has_region_size(?p).
  - id: put_fits_turning
    doc: the object fits the box's footprint whatever its turn about the vertical
    rule: >-
      put_fits(?a, ?p) :- action_identity(?a, put), goal_place(?a, ?p), put_extent(?a, ?d, ?h),
      region_size(?p, ?x, ?y, ?z), ?d <= ?x, ?d <= ?y.
  - id: put_fits_turned
    doc: or it fits turned the right way about the vertical (then it keeps that turn)
    rule: >-
      put_fits(?a, ?p) :- action_identity(?a, put), goal_place(?a, ?p), put_kept_extent(?a, ?w, ?l, ?h),
      region_size(?p, ?x, ?y, ?z), ?w <= ?x, ?l <= ?y.
  - id: put_too_small
    rule: rejected_region(?a, ?p, too_small) :- action_identity(?a, put), goal_place(?a, ?p), has_region_size(?p), not put_fits(?a, ?p).
  - id: put_too_low
    rule: >-
      rejected_region(?a, ?p, too_low) :- action_identity(?a, put), goal_place(?a, ?p), put_extent(?a, ?d, ?h),
      region_size(?p, ?x, ?y, ?z), ?h > ?z.
  - id: put_upright
    doc: upright - the pointing direction down, against the region's up
    rule: >-
      goal_constraint(?a, ?p, against, pointing_direction, ?v) :- action_identity(?a, put), upright(?a),
      goal_place(?a, ?p), region_up(?p, ?v).

  # ---- passages for the actions that travel: a through hole on the way is crossed aligned, as for insert ----
  - id: passage_place_travel
    doc: a through hole, other than the goal place, whose section the object's section fits at some roll
    rule: >-
      passage_place(?a, ?p) :- action_identity(?a, ?i), moves_through(?i), manipulated_object(?a, ?o),
      through_hole(?p), section_clearance(?o, ?p, ?c), ?c > 0, not goal_place(?a, ?p), not hole_taken(?a, ?p).

constraints:
  - id: extract_from_no_hole
    severity: error
    message: "extract {?o} from {?b}: {?o} is in no hole of {?b} and around no shaft of it (occupies)"
    deny: "action_identity(?a, extract), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_extracted_from(?a)"
  - id: put_without_place
    severity: error
    message: "put {?o} into {?b}: {?b} is not a place"
    deny: "action_identity(?a, put), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_goal_place(?a)"
  - id: put_region_rejected
    severity: error
    message: "put {?o} into {?p}: {?p} cannot take it ({?why}: {?o} stands {?h} m high and needs a footprint of {?w} m across to turn freely)"
    deny: "action_identity(?a, put), manipulated_object(?a, ?o), rejected_region(?a, ?p, ?why), ?why != not_a_box_place, put_extent(?a, ?w, ?h)"
  - id: put_region_not_box
    severity: error
    message: "put {?o} into {?p}: {?p} is not a box place (put needs a floor and a footprint)"
    deny: "action_identity(?a, put), manipulated_object(?a, ?o), rejected_region(?a, ?p, not_a_box_place)"
  - id: move_without_place
    severity: error
    message: "move {?o} to {?b}: {?b} is not a place"
    deny: "action_identity(?a, move), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_goal_place(?a)"

