plugin_paths: [no_such_folder]
plugins:
  samplers:
    grasp_pose: {plugin: bad_anything}
