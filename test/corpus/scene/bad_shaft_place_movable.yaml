# corpus case: a shaft place around a movable body
name: bad_shaft_place_movable
workspace: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.2]}
bodies:
  - name: pin
    class: Pin
    mobility: movable
    geometry: {type: cylinder, radius: 0.005, length: 0.04}
    pose: {position: [0, 0, 0.05]}
places:
  - {name: S1, shaft: {body: pin}}
