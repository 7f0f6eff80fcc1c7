# A tower goal that breaks the stack domain's rule (nothing goes onto a narrower object):
# Big (radius 5 cm) onto Small (radius 3 cm) has no plan, and the run says why.
robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: stack}
problem: {scene: wide_on_narrow_scene.yaml, tower: [Big, Small]}
seed: 1
plugins:
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 60}
