robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem:
  scene: ../../../examples/scenes/set_table.yaml
  goal:
    - {object: cup, region: cup_mat}
    - {object: jar, region: cup_mat}
