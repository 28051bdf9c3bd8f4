doc: "count, sum, min, max and list aggregates: grouped by the variables shared with the rest of the rule."
relations:
  - "part(assembly: id, part: id)"
  - "weight(part: id, kg: number)"
facts:
  - part(car, wheel1)
  - part(car, wheel2)
  - part(car, engine)
  - part(bike, wheel3)
  - part(bike, frame)
  - part(kite, string1)
  - weight(wheel1, 10)
  - weight(wheel2, 10)
  - weight(engine, 150)
  - weight(wheel3, 2)
  - weight(frame, 8.5)
  - assembly(car)
  - assembly(bike)
  - assembly(kite)
  - assembly(boat)
rules:
  - parts(?a, ?n) :- ?n = count { part(?a, ?p) }.
  - parts_or_zero(?a, ?n) :- assembly(?a), ?n = count { part(?a, ?p) }.
  - mass(?a, ?m) :- assembly(?a), ?m = sum ?w { part(?a, ?p), weight(?p, ?w) }.
  - lightest(?a, ?m) :- ?m = min ?w { part(?a, ?p), weight(?p, ?w) }.
  - heaviest(?a, ?m) :- ?m = max ?w { part(?a, ?p), weight(?p, ?w) }.
  - part_list(?a, ?l) :- ?l = list ?p { part(?a, ?p) }.
  - total_parts(?n) :- ?n = count { part(?a, ?p) }.
queries:
  - parts(?a, ?n)
  - parts_or_zero(?a, ?n)
  - mass(?a, ?m)
  - lightest(?a, ?m)
  - heaviest(?a, ?m)
  - part_list(?a, ?l)
  - total_parts(?n)
  - "?n = count { part(?a, ?p), not weight(?p, _) }"
