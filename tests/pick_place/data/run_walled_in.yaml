# The walled-in can (walled_in.yaml): refused at once, naming the can.
robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: walled_in.yaml, object: can1, region: target}
plugins:
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
    base_pose: {plugin: uniform}
