# Only a sampler: `refinery check` creates it with its settings.
plugins:
  samplers:
    grasp_pose: {plugin: ff}
