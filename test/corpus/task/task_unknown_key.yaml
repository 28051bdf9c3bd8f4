# corpus case: an unknown key of the task section
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: in1, identity: insert, object: O2, reference: O1}
task: {reorder: true, retries: 3}
