# Build a tower of three blocks (the stack domain's tower generator): block1 on block2 on
# block3. Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: stack}
problem: {scenario: tower, blocks: 3}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
