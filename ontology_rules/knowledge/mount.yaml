doc: >
  mount: a moving part with a bore (a gear, a washer, a bushing) goes onto a fixed shaft (docs/onto.md). The roles
  of insert swapped: the object carries the hole, the reference is the shaft body (or its shaft place), so the
  action has its own identity and its own denials; insert's rules, which look for holes of the reference, never
  fire for it. The output vocabulary is mapping.yaml's goal_place, so the query constructor and every strategy
  treat a mount as they treat an insertion into the shaft place's opening above the tip.

  Facts the query layer computes (C++, query/OntoGoals.cpp), besides the scene's:
    shaft_of(?p, ?b)                     ?p is the shaft place of fixed shaft ?b (places: {shaft: {body: ?b}})
    bore_of(?o, ?h)                      ?h is a hole of body ?o (a block's, declared or detected in its mesh)
    bore_fit(?a, ?h, ?p, ?c)             radial clearance of shaft ?p's section in bore ?h's (metres; <= 0 no fit)
    bore_roll(?a, ?h, ?p, ?n)            rolls of the pair about the axis: 0 free (a round pair), else n of them
    shaft_travel(?a, ?p, ?t)             how far the best bore's leading opening slides below the tip before the
                                         part touches something (the base, a shoulder, a part already on it)
imports:
  - envon.yaml
  - actions.yaml
  - mapping.yaml

relations:
  - "shaft_of(place: id, body: id)"
  - "bore_of(object: id, bore: id)"
  - "bore_fit(action: id, bore: id, place: id, clearance: number)"
  - "bore_roll(action: id, bore: id, place: id, order: number)"
  - "shaft_travel(action: id, place: id, metres: number)"
  - "candidate_shaft(action: id, place: id)"
  - "mount_bore(action: id, place: id, bore: id)"
  - "rejected_shaft(action: id, place: id, reason: id)"
  - "mount_constraint(action: id, place: id, relation: id, element: id, target: id)"
  - "mount_roll(action: id, place: id, order: number)"

facts:
  - instance_of(mount, PrimitiveActionIdentity)
  - moves_through(mount)

rules:
  - id: candidate_shaft_body
    doc: the shaft places of the reference body
    rule: candidate_shaft(?a, ?p) :- action_identity(?a, mount), reference_geometry(?a, ?b), shaft_of(?p, ?b).
  - id: candidate_shaft_place
    doc: the reference is a shaft place itself
    rule: candidate_shaft(?a, ?p) :- action_identity(?a, mount), reference_geometry(?a, ?p), shaft_of(?p, _).
  - has_candidate_shaft(?a) :- candidate_shaft(?a, _).
  - has_bore(?o) :- bore_of(?o, _).
  - id: bore_fits
    doc: a bore of the object through which the shaft's section passes at some roll
    rule: >-
      mount_bore(?a, ?p, ?h) :- candidate_shaft(?a, ?p), manipulated_object(?a, ?o), bore_of(?o, ?h),
      bore_fit(?a, ?h, ?p, ?c), ?c > 0.
  - shaft_fits(?a, ?p) :- mount_bore(?a, ?p, _).
  - id: free_shaft
    doc: the part slides down the shaft before it touches anything
    rule: free_shaft(?a, ?p) :- shaft_travel(?a, ?p, ?t), ?t > 0.0002.
  - id: goal_place_shaft
    doc: mount onto a shaft - the shaft place of every shaft that a bore fits and that leaves travel
    rule: goal_place(?a, ?p) :- shaft_fits(?a, ?p), free_shaft(?a, ?p), not goal_named(?a).
  - id: rejected_bore
    rule: rejected_shaft(?a, ?p, bore_too_small) :- candidate_shaft(?a, ?p), not shaft_fits(?a, ?p).
  - id: rejected_no_travel
    rule: rejected_shaft(?a, ?p, no_free_length) :- shaft_fits(?a, ?p), not free_shaft(?a, ?p).
  - id: tried_shafts
    rule: tried_shafts(?a, ?l) :- ?l = list ?p { candidate_shaft(?a, ?p) }.
  - id: mount_collinear
    doc: the bore's axis on the shaft's axis (the goal region is on it; recorded for the explanation)
    rule: mount_constraint(?a, ?p, collinear, bore_axis, shaft_axis) :- goal_place(?a, ?p), action_identity(?a, mount).
  - id: mount_roll
    doc: the rolls the goal allows about the axis - 0 free (a round pair), else one of n
    rule: mount_roll(?a, ?p, ?n) :- goal_place(?a, ?p), mount_bore(?a, ?p, ?h), bore_roll(?a, ?h, ?p, ?n).

constraints:
  - id: mount_part_without_bore
    severity: error
    message: "mount {?o} onto {?b}: {?o} has no bore (no hole of a block, declared or detected in its mesh) to go onto a shaft"
    deny: "action_identity(?a, mount), manipulated_object(?a, ?o), reference_geometry(?a, ?b), not has_bore(?o)"
  - id: mount_onto_no_shaft
    severity: error
    message: "mount {?o} onto {?b}: {?b} is no shaft (no place of the scene is the free space around it: places: [{name: ..., shaft: {body: {?b}}}])"
    deny: "action_identity(?a, mount), manipulated_object(?a, ?o), reference_geometry(?a, ?b), has_bore(?o), not has_candidate_shaft(?a)"
  - id: mount_without_goal_place
    severity: error
    message: "mount {?o} onto {?b}: no shaft fits a bore of {?o} and leaves it room to go on (tried {?tried})"
    deny: "action_identity(?a, mount), manipulated_object(?a, ?o), reference_geometry(?a, ?b), has_bore(?o), not has_goal_place(?a), tried_shafts(?a, ?tried)"
  - id: mount_bore_rejected
    severity: warning
    message: "mount {?o}: shaft {?p} rejected for bore {?h}: radial clearance {?c} m (the shaft's section does not pass through the bore's)"
    deny: "action_identity(?a, mount), manipulated_object(?a, ?o), not has_goal_place(?a), rejected_shaft(?a, ?p, bore_too_small), bore_fit(?a, ?h, ?p, ?c)"
  - id: mount_no_travel
    severity: warning
    message: "mount {?o}: shaft {?p} rejected: no free length above what it stands on ({?o} touches something {?t} m below the tip)"
    deny: "action_identity(?a, mount), manipulated_object(?a, ?o), not has_goal_place(?a), rejected_shaft(?a, ?p, no_free_length), shaft_travel(?a, ?p, ?t)"

