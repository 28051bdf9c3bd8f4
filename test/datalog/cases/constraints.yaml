doc: Constraints (denials) with severities and messages interpolating variables.
relations:
  - "clearance(o: id, p: id, c: number)"
facts:
  - clearance(o1, p1, 0.002)
  - clearance(o2, p1, -0.001)
  - clearance(o3, p2, 0.01)
constraints:
  - id: no_fit
    severity: error
    message: "{?o} does not fit into {?p} (clearance {?c})"
    deny: clearance(?o, ?p, ?c), ?c <= 0
  - id: tight
    severity: warning
    message: "{?o} fits tightly into {?p}"
    deny: "clearance(?o, ?p, ?c), ?c > 0, ?c < 0.005"
  - ":- clearance(?o, ?p, ?c), ?c > 1."
