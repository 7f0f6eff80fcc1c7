# A tower on a table out of reach from the start, its bottom block in no region: built
# from a base pose by the table (far_tower_scene.yaml).
robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: stack}
problem: {scene: far_tower_scene.yaml, tower: [red, green, blue]}
seed: 1
plugins:
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 60}
