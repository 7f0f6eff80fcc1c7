# The stack domain's tower generator on the Franka Panda: three blocks to build into one
# tower (block1 on block2 on block3). `layout: reach` puts the table at the Panda's shoulder
# height and the blocks straight ahead, the area's far corners where its arm reaches, with
# a spare spot on either side; the arm starts `ready` (docs/robots.md, "Named states").
# Grasps from above: side grasps of blocks this low put the hand into the table.
robot: ../models/panda/panda.urdf
domain: {plugin: stack, grasps: [side, top]}
problem: {scenario: tower, blocks: 3, layout: reach}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
