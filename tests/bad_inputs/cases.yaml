# The bad-input corpus: each case is a command line (after `refinery`, run in this folder;
# {dir} is this folder, {plugins} the build folder of the hostile test plugins of
# CMakeLists.txt) that must exit with code 2 and print exactly one line,
# `refinery: error: ...`, matching `error` (an ECMAScript regex that names the file and the
# line, key or element at fault). bad_inputs_test runs one ctest per case.
cases:

  # --- config ----------------------------------------------------------------
  - name: config_missing_file
    args: 'check config/no_such_config.yaml'
    error: 'no_such_config\.yaml.*(not found|No such file|cannot)'
  - name: config_empty
    args: 'check config/empty.yaml'
    error: 'config/empty\.yaml: the config is empty'
  - name: config_yaml_syntax
    args: 'check config/yaml_syntax.yaml'
    error: 'config/yaml_syntax\.yaml:\d+:\d+'
  - name: config_unknown_key
    args: 'check config/unknown_key.yaml'
    error: 'config/unknown_key\.yaml:4:\d+.*''refinment'''
  - name: config_top_is_list
    args: 'check config/top_is_list.yaml'
    error: 'config/top_is_list\.yaml:1:\d+.*mapping'
  - name: config_missing_robot
    args: 'check config/missing_robot.yaml'
    error: 'config/missing_robot\.yaml:1:\d+.*robot.*no_such_robot\.urdf'
  - name: config_domain_file_form
    args: 'check config/domain_file_form.yaml'
    error: 'config/domain_file_form\.yaml:2:\d+.*domain: expected the domain plugin, e\.g\. \{plugin: pick_place\}'
  - name: config_unknown_domain
    args: 'check config/unknown_domain.yaml'
    error: 'unknown_domain\.yaml.*kitchen'
  - name: config_domain_unknown_setting
    args: 'check config/domain_unknown_setting.yaml'
    error: 'config/domain_unknown_setting\.yaml:2:\d+.*pdl'
  - name: config_domain_negative_base_square
    args: 'check config/domain_negative_base_square.yaml'
    error: 'config/domain_negative_base_square\.yaml:2:\d+: domain\.base_square: must be a finite number > 0'
  - name: config_no_samplers
    args: 'check config/no_samplers.yaml'
    error: 'config/no_samplers\.yaml: plugins\.samplers: no sampler for parameter type .grasp_pose_left. .*add grasp_pose_left or grasp_pose'
  - name: run_no_samplers
    args: 'run config/no_samplers.yaml'
    error: 'config/no_samplers\.yaml: plugins\.samplers: no sampler for parameter type .grasp_pose_left.'
  - name: config_robot_is_a_folder
    args: 'check config/robot_is_a_folder.yaml'
    error: 'config/robot_is_a_folder\.yaml:1:\d+: robot: not a file'
  - name: config_goal_not_a_list
    args: 'check config/goal_not_a_list.yaml'
    error: 'config/goal_not_a_list\.yaml:3:\d+.*problem\.goal.*list of placements'
  - name: config_goal_region_twice
    args: 'check config/goal_region_twice.yaml'
    error: 'config/goal_region_twice\.yaml:7:\d+.*cup_mat.*takes two objects'
  - name: config_base_motion_flag
    args: 'check config/base_motion_flag.yaml'
    error: 'config/base_motion_flag\.yaml:3:\d+.*base_motion: is no longer set by hand'
  - name: config_scenario_and_scene
    args: 'check config/scenario_and_scene.yaml'
    error: 'config/scenario_and_scene\.yaml:3:\d+.*exactly one of ''scenario'''
  - name: config_problem_without_source
    args: 'check config/problem_without_source.yaml'
    error: 'config/problem_without_source\.yaml:3:\d+.*exactly one of ''scenario'''
  - name: config_scenario_number_out_of_range
    args: 'check config/scenario_number_out_of_range.yaml'
    error: 'config/scenario_number_out_of_range\.yaml:3:\d+.*number'
  - name: config_unknown_scenario
    args: 'check config/unknown_scenario.yaml'
    error: 'config/unknown_scenario\.yaml:3:\d+.*levitation'
  - name: config_seed_not_a_number
    args: 'check config/seed_not_a_number.yaml'
    error: 'config/seed_not_a_number\.yaml:4:\d+.*seed'
  - name: config_seed_negative
    args: 'check config/seed_negative.yaml'
    error: 'config/seed_negative\.yaml:4:\d+.*seed'
  - name: config_plugin_spec_not_a_map
    args: 'check config/plugin_spec_not_a_map.yaml'
    error: 'config/plugin_spec_not_a_map\.yaml:5:\d+.*task_planner.*mapping'
  - name: config_plugin_spec_without_plugin
    args: 'check config/plugin_spec_without_plugin.yaml'
    error: 'config/plugin_spec_without_plugin\.yaml:5:\d+.*plugin'
  - name: config_unknown_plugin
    args: 'check config/unknown_plugin.yaml'
    error: 'config/unknown_plugin\.yaml:5:\d+.*fast_downward_9000'
  - name: config_plugin_unknown_setting
    args: 'check config/plugin_unknown_setting.yaml'
    error: 'config/plugin_unknown_setting\.yaml:5:\d+.*''time_limt'''
  - name: config_ompl_unknown_planner
    args: 'check config/ompl_unknown_planner.yaml'
    error: 'config/ompl_unknown_planner\.yaml:5:\d+.*TeleportConnect'
  - name: config_negative_time_limit
    args: 'check config/negative_time_limit.yaml'
    error: 'config/negative_time_limit\.yaml:5:\d+.*time_limit'
  - name: config_negative_max_checks
    args: 'check config/negative_max_checks.yaml'
    error: 'config/negative_max_checks\.yaml:5:\d+.*max_checks'
  - name: config_post_turn_too_large
    args: 'check config/post_turn_too_large.yaml'
    error: 'config/post_turn_too_large\.yaml:3:\d+.*problem\.post_turn: must be 0 to 45 degrees'
  - name: config_feature_fixed_not_bool
    args: 'check config/feature_fixed_not_bool.yaml'
    error: 'config/feature_fixed_not_bool\.yaml:8:\d+.*obstruction_distance\.fixed'
  - name: config_warm_start_no_sampler
    args: 'check config/warm_start_no_sampler.yaml'
    error: 'config/warm_start_no_sampler\.yaml:8:\d+.*training\.warm_start.*sampler'
  - name: config_warm_start_unknown_plugin
    args: 'check config/warm_start_unknown_plugin.yaml'
    error: 'config/warm_start_unknown_plugin\.yaml:11:\d+.*training\.warm_start\.sampler.*hand_made'
  - name: config_nan_padding
    args: 'check config/nan_padding.yaml'
    error: 'config/nan_padding\.yaml:5:\d+.*padding'
  - name: config_unknown_parameter_type
    args: 'check config/unknown_parameter_type.yaml'
    error: 'config/unknown_parameter_type\.yaml:6:\d+.*elbow_pose'
  - name: config_unknown_algorithm
    args: 'check config/unknown_algorithm.yaml'
    error: 'config/unknown_algorithm\.yaml:4:\d+.*prayer'
  - name: config_negative_iterations
    args: 'check config/negative_iterations.yaml'
    error: 'config/negative_iterations\.yaml:4:\d+.*max_iterations'
  - name: config_timing_negative_acceleration
    args: 'check config/timing_negative_acceleration.yaml'
    error: 'config/timing_negative_acceleration\.yaml:4:\d+: timing\.acceleration\.angular: must be a finite number > 0'
  - name: config_timing_unknown_joint
    args: 'check config/timing_unknown_joint.yaml'
    error: 'config/timing_unknown_joint\.yaml:6:\d+: timing\.joints\.l_elbow_flx_joint: robot ''pr2_lite'' has no joint or variable'
  - name: config_infinite_time_limit
    args: 'check config/infinite_time_limit.yaml'
    error: 'config/infinite_time_limit\.yaml:4:\d+.*time_limit'
  - name: config_plugin_paths_not_a_list
    args: 'check config/plugin_paths_not_a_list.yaml'
    error: 'config/plugin_paths_not_a_list\.yaml:4:\d+.*plugin_paths'
  - name: config_yaml_alias_loop
    args: 'check config/yaml_alias_loop.yaml'
    error: 'config/yaml_alias_loop\.yaml:1:\d+'
  - name: config_deep_nesting
    args: 'check config/deep_nesting.yaml'
    error: 'config/deep_nesting\.yaml:1:\d+: malformed YAML: nested \d+ levels deep'
  - name: config_binary
    args: 'check config/binary.yaml'
    error: 'config/binary\.yaml:1:\d+'
  - name: config_key_is_a_mapping
    args: 'check config/key_is_a_mapping.yaml'
    error: 'config/key_is_a_mapping\.yaml:6:\d+: plugins\.samplers: expected a key name, got a mapping'
  - name: config_is_a_folder
    args: 'check config'
    error: 'config: .*folder'
  - name: run_missing_config
    args: 'run config/no_such_config.yaml'
    error: 'no_such_config\.yaml.*(not found|No such file|cannot)'
  - name: run_unknown_key
    args: 'run config/unknown_key.yaml --seed 3'
    error: 'config/unknown_key\.yaml:4:\d+.*''refinment'''

  # --- scene -----------------------------------------------------------------
  - name: scene_unknown_key
    args: 'check scene/run_unknown_key.yaml'
    error: 'scene/unknown_key\.yaml:8:\d+.*obstacels'
  - name: scene_negative_radius
    args: 'check scene/run_negative_radius.yaml'
    error: 'scene/negative_radius\.yaml:5:\d+.*radius'
  - name: scene_nan_box_size
    args: 'check scene/run_nan_box_size.yaml'
    error: 'scene/nan_box_size\.yaml:5:\d+.*size'
  - name: scene_inf_position
    args: 'check scene/run_inf_position.yaml'
    error: 'scene/inf_position\.yaml:7:\d+.*position'
  - name: scene_duplicate_name
    args: 'check scene/run_duplicate_name.yaml'
    error: 'scene/duplicate_name\.yaml:8:\d+.*can1'
  - name: scene_on_unknown_table
    args: 'check scene/run_on_unknown_table.yaml'
    error: 'scene/on_unknown_table\.yaml:6:\d+.*desk'
  - name: scene_missing_mesh
    args: 'check scene/run_missing_mesh.yaml'
    error: 'scene/missing_mesh\.yaml:5:\d+.*no_such_mug\.stl'
  - name: scene_broken_mesh
    args: 'check scene/run_broken_mesh.yaml'
    error: 'scene/broken_mesh\.yaml:5:\d+.*broken\.stl'
  - name: scene_unknown_group_state
    args: 'check scene/run_unknown_group_state.yaml'
    error: 'scene/unknown_group_state\.yaml: robot\.group_states\.left_arm: .*waving'
  - name: scene_unknown_joint
    args: 'check scene/run_unknown_joint.yaml'
    error: 'scene/unknown_joint\.yaml: robot\.joints\.l_wrist_teleport_joint: .*l_wrist_teleport_joint'
  - name: scene_joint_out_of_limits
    args: 'check scene/run_joint_out_of_limits.yaml'
    error: 'scene/joint_out_of_limits\.yaml: robot\.joints\.l_elbow_flex_joint: 5 is outside the joint.s limits \[-2\.3213, 0\]'
  - name: scene_torso_without_torso_group
    args: 'check scene/run_torso_without_group.yaml'
    error: 'scene/torso_without_group\.yaml.*robot\.torso: robot .panda. has no SRDF group .torso. of one joint; name the joint with robot\.torso_joint'
  - name: scene_goal_in_scene
    args: 'check scene/run_goal_in_scene.yaml'
    error: 'scene/goal_in_scene\.yaml:10:\d+: unknown key .tower. \(valid keys: objects, obstacles, regions, robot, tables\); if it is the problem.s, such as its goal, it goes in the run config.s problem: \{scene: FILE, tower: \.\.\.\}'
  - name: scene_object_unknown_key_lists_rpy
    args: 'check scene/run_object_unknown_key.yaml'
    error: 'scene/object_unknown_key\.yaml:8:\d+: objects\[0\]: unknown key .colour. \(valid keys: name, on, position, rpy, shape, yaw\)'
  - name: scene_nan_base
    args: 'check scene/run_nan_base.yaml'
    error: 'scene/nan_base\.yaml:11:\d+.*base'
  - name: scene_yaml_syntax
    args: 'check scene/run_yaml_syntax.yaml'
    error: 'scene/yaml_syntax\.yaml:6:\d+'
  - name: scene_shape_not_a_map
    args: 'check scene/run_shape_not_a_map.yaml'
    error: 'scene/shape_not_a_map\.yaml:5:\d+.*shape'
  - name: scene_key_is_a_list
    args: 'check scene/run_key_is_a_list.yaml'
    error: 'scene/key_is_a_list\.yaml:4:\d+: tables\[0\]: expected a key name, got a list'
  - name: scene_unknown_goal_object
    args: 'check scene/run_unknown_goal_object.yaml'
    error: 'scene/run_unknown_goal_object\.yaml:3:\d+.*ghost_can'
  - name: scene_goal_region_unknown
    args: 'check scene/run_goal_region_unknown.yaml'
    error: 'scene/run_goal_region_unknown\.yaml:3:\d+.*nowhere'
  - name: scene_missing_file
    args: 'check scene/run_missing_scene.yaml'
    error: 'scene/run_missing_scene\.yaml:3:\d+.*no_such_scene\.yaml'

  # --- robot -----------------------------------------------------------------
  - name: urdf_missing_file
    args: 'robot robot/no_such_robot.urdf'
    error: 'robot/no_such_robot\.urdf.*not found'
  - name: urdf_is_a_folder
    args: 'robot robot'
    error: 'robot: .*folder'
  - name: urdf_empty
    args: 'robot robot/empty.urdf'
    error: 'robot/empty\.urdf'
  - name: urdf_malformed_xml
    args: 'robot robot/malformed_xml.urdf'
    error: 'robot/malformed_xml\.urdf'
  - name: urdf_not_a_robot
    args: 'robot robot/not_a_robot.urdf'
    error: 'robot/not_a_robot\.urdf.*robot'
  - name: urdf_nan_limit
    args: 'robot robot/nan_limit.urdf'
    error: 'robot/nan_limit\.urdf.*hinge'
  - name: urdf_inf_limit
    args: 'robot robot/inf_limit.urdf'
    error: 'robot/inf_limit\.urdf.*hinge'
  - name: urdf_reversed_limits
    args: 'robot robot/reversed_limits.urdf'
    error: 'robot/reversed_limits\.urdf:\d+: joint ''hinge'''
  - name: urdf_unknown_mimic
    args: 'robot robot/unknown_mimic.urdf'
    error: 'robot/unknown_mimic\.urdf:\d+: joint ''hinge'': mimics unknown joint ''ghost'''
  - name: urdf_missing_mesh
    args: 'robot robot/missing_mesh.urdf'
    error: 'robot/missing_mesh\.urdf.*link ''b''.*package://my_robot/meshes/part\.stl'
  - name: urdf_broken_mesh
    args: 'robot robot/broken_mesh.urdf'
    error: 'robot/broken_mesh\.urdf.*link ''b''.*broken\.stl'
  - name: urdf_truncated_binary_mesh
    args: 'robot robot/truncated_binary_mesh.urdf'
    error: 'robot/truncated_binary_mesh\.urdf.*link ''b''.*truncated_binary\.stl'
  - name: urdf_negative_box
    args: 'robot robot/negative_box.urdf'
    error: 'robot/negative_box\.urdf.*link ''b''.*box'
  - name: urdf_nan_axis
    args: 'robot robot/nan_axis.urdf'
    error: 'robot/nan_axis\.urdf: .*axis.*joint \[hinge\]'
  - name: urdf_zero_axis
    args: 'robot robot/zero_axis.urdf'
    error: 'robot/zero_axis\.urdf.*hinge.*axis'
  - name: urdf_nan_origin
    args: 'robot robot/nan_origin.urdf'
    error: 'robot/nan_origin\.urdf: .*origin.*joint \[hinge\]'
  - name: urdf_cyclic
    args: 'robot robot/cyclic.urdf'
    error: 'robot/cyclic\.urdf'
  - name: urdf_disconnected
    args: 'robot robot/disconnected.urdf'
    error: 'robot/disconnected\.urdf.*(root|connected)'
  - name: urdf_unknown_child_link
    args: 'robot robot/unknown_child_link.urdf'
    error: 'robot/unknown_child_link\.urdf.*ghost'

  # --- srdf ------------------------------------------------------------------
  - name: srdf_unknown_group_joint
    args: 'robot srdf/arm.urdf --srdf srdf/unknown_group_joint.srdf'
    error: 'srdf/unknown_group_joint\.srdf:\d+.*knuckle'
  - name: srdf_unknown_chain_link
    args: 'robot srdf/arm.urdf --srdf srdf/unknown_chain_link.srdf'
    error: 'srdf/unknown_chain_link\.srdf:\d+.*fingertip'
  - name: srdf_unknown_subgroup
    args: 'robot srdf/arm.urdf --srdf srdf/unknown_subgroup.srdf'
    error: 'srdf/unknown_subgroup\.srdf:\d+.*palm'
  - name: srdf_state_unknown_group
    args: 'robot srdf/arm.urdf --srdf srdf/state_unknown_group.srdf'
    error: 'srdf/state_unknown_group\.srdf:\d+.*claw'
  - name: srdf_state_bad_value
    args: 'robot srdf/arm.urdf --srdf srdf/state_bad_value.srdf'
    error: 'srdf/state_bad_value\.srdf:\d+.*wide'
  - name: srdf_state_nan_value
    args: 'robot srdf/arm.urdf --srdf srdf/state_nan_value.srdf'
    error: 'srdf/state_nan_value\.srdf:\d+.*nan'
  - name: srdf_disable_unknown_link
    args: 'robot srdf/arm.urdf --srdf srdf/disable_unknown_link.srdf'
    error: 'srdf/disable_unknown_link\.srdf:\d+.*ghost'
  - name: srdf_cyclic_groups
    args: 'robot srdf/arm.urdf --srdf srdf/cyclic_groups.srdf'
    error: 'srdf/cyclic_groups\.srdf:\d+.*g[12]'
  - name: srdf_end_effector_unknown_group
    args: 'robot srdf/arm.urdf --srdf srdf/end_effector_unknown_group.srdf'
    error: 'srdf/end_effector_unknown_group\.srdf:\d+.*claw'
  - name: srdf_malformed_xml
    args: 'robot srdf/arm.urdf --srdf srdf/malformed_xml.srdf'
    error: 'srdf/malformed_xml\.srdf:\d+'
  - name: srdf_wrong_robot_name
    args: 'robot srdf/arm.urdf --srdf srdf/wrong_robot_name.srdf'
    error: 'srdf/wrong_robot_name\.srdf:\d+.*other_robot'
  - name: srdf_missing_file
    args: 'robot srdf/arm.urdf --srdf srdf/no_such.srdf'
    error: 'srdf/no_such\.srdf.*not found'

  # --- pddl ------------------------------------------------------------------
  - name: pddl_unbalanced
    args: 'plan pddl/unbalanced.pddl pddl/problem.pddl'
    error: 'pddl/unbalanced\.pddl:2:3.*never closed'
  - name: pddl_extra_paren
    args: 'plan pddl/extra_paren.pddl pddl/problem.pddl'
    error: 'pddl/extra_paren\.pddl:2:1.*unexpected ''\)'''
  - name: pddl_undefined_type
    args: 'plan pddl/undefined_type.pddl pddl/problem.pddl'
    error: 'pddl/undefined_type\.pddl:4:\d+.*unknown type ''chamber'''
  - name: pddl_undefined_predicate
    args: 'plan pddl/undefined_predicate.pddl pddl/problem.pddl'
    error: 'pddl/undefined_predicate\.pddl:4:\d+.*unknown predicate ''q'''
  - name: pddl_wrong_arity
    args: 'plan pddl/wrong_arity.pddl pddl/problem.pddl'
    error: 'pddl/wrong_arity\.pddl:4:\d+.*takes 1 argument'
  - name: pddl_unbound_variable
    args: 'plan pddl/unbound_variable.pddl pddl/problem.pddl'
    error: 'pddl/unbound_variable\.pddl:4:\d+.*\?b is not bound'
  - name: pddl_unsupported_requirement
    args: 'plan pddl/unsupported_requirement.pddl pddl/problem.pddl'
    error: 'pddl/unsupported_requirement\.pddl:2:\d+.*:durative-actions is not supported'
  - name: pddl_derived
    args: 'plan pddl/derived.pddl pddl/problem.pddl'
    error: 'pddl/derived\.pddl:3:\d+.*:derived'
  - name: pddl_numeric_effect
    args: 'plan pddl/numeric_effect.pddl pddl/problem.pddl'
    error: 'pddl/numeric_effect\.pddl:2:\d+.*assign'
  - name: pddl_duplicate_action
    args: 'plan pddl/duplicate_action.pddl pddl/problem.pddl'
    error: 'pddl/duplicate_action\.pddl:4:\d+.*''a'''
  - name: pddl_not_a_domain
    args: 'plan pddl/not_a_domain.pddl pddl/problem.pddl'
    error: 'pddl/not_a_domain\.pddl:1:\d+.*domain'
  - name: pddl_unterminated_comment_garbage
    args: 'plan pddl/unterminated_comment_garbage.pddl pddl/problem.pddl'
    error: 'pddl/unterminated_comment_garbage\.pddl:\d+:\d+'
  - name: pddl_empty_domain
    args: 'plan pddl/empty_domain.pddl pddl/problem.pddl'
    error: 'pddl/empty_domain\.pddl:1:1'
  - name: pddl_deep_nesting_domain
    args: 'plan pddl/deep_nesting_domain.pddl pddl/problem.pddl'
    error: 'pddl/deep_nesting_domain\.pddl:4:\d+.*nest'
  - name: pddl_deep_parens_domain
    args: 'plan pddl/deep_parens_domain.pddl pddl/problem.pddl'
    error: 'pddl/deep_parens_domain\.pddl:2:\d+.*nest'
  - name: pddl_problem_unknown_object
    args: 'plan pddl/domain.pddl pddl/problem_unknown_object.pddl'
    error: 'pddl/problem_unknown_object\.pddl:3:\d+.*unknown object ''b'''
  - name: pddl_problem_unknown_type
    args: 'plan pddl/domain.pddl pddl/problem_unknown_type.pddl'
    error: 'pddl/problem_unknown_type\.pddl:2:\d+.*unknown type ''rom'''
  - name: pddl_problem_no_goal
    args: 'plan pddl/domain.pddl pddl/problem_no_goal.pddl'
    error: 'pddl/problem_no_goal\.pddl:1:1.*no \(:goal'
  - name: pddl_problem_wrong_arity
    args: 'plan pddl/domain.pddl pddl/problem_wrong_arity.pddl'
    error: 'pddl/problem_wrong_arity\.pddl:3:\d+.*takes 1 argument'
  - name: pddl_problem_unknown_predicate
    args: 'plan pddl/domain.pddl pddl/problem_unknown_predicate.pddl'
    error: 'pddl/problem_unknown_predicate\.pddl:3:\d+.*at-robot'
  - name: pddl_problem_binary
    args: 'plan pddl/domain.pddl pddl/problem_binary.pddl'
    error: 'pddl/problem_binary\.pddl:3:\d+'
  - name: pddl_deep_nesting_problem
    args: 'plan pddl/domain.pddl pddl/deep_nesting_problem.pddl'
    error: 'pddl/deep_nesting_problem\.pddl:4:\d+.*nest'
  - name: pddl_missing_domain
    args: 'plan pddl/no_such_domain.pddl pddl/problem.pddl'
    error: 'pddl/no_such_domain\.pddl.*(not found|cannot)'
  - name: pddl_domain_is_a_folder
    args: 'plan pddl pddl/problem.pddl'
    error: 'pddl: .*folder'
  - name: pddl_missing_problem
    args: 'plan pddl/domain.pddl pddl/no_such_problem.pddl'
    error: 'pddl/no_such_problem\.pddl.*(not found|cannot)'

  # --- plugin ----------------------------------------------------------------
  - name: plugin_factory_throws
    args: 'check plugin/factory_throws.yaml'
    env: {REFINERY_PLUGIN_PATH: '{plugins}/throwing'}
    error: 'plugin/factory_throws\.yaml:4:\d+.*bad_throws.*the factory refuses to work'
  - name: plugin_factory_multi_line
    args: 'check plugin/factory_multi_line.yaml'
    env: {REFINERY_PLUGIN_PATH: '{plugins}/throwing'}
    error: 'plugin/factory_multi_line\.yaml:4:\d+.*bad_multi_line.*first line.*second line'
  - name: plugin_factory_throws_int
    args: 'check plugin/factory_throws_int.yaml'
    env: {REFINERY_PLUGIN_PATH: '{plugins}/throwing'}
    error: 'plugin/factory_throws_int\.yaml:4:\d+.*bad_throws_int'
  - name: plugin_factory_returns_null
    args: 'check plugin/factory_returns_null.yaml'
    env: {REFINERY_PLUGIN_PATH: '{plugins}/throwing'}
    error: 'plugin/factory_returns_null\.yaml:4:\d+.*bad_null'
  - name: plugin_wrong_abi
    args: 'check plugin/wrong_abi.yaml'
    env: {REFINERY_PLUGIN_PATH: '{plugins}/wrong_abi'}
    error: 'plugin/wrong_abi\.yaml:4:\d+.*bad_wrong_abi.*12345'
  - name: plugin_not_a_plugin
    args: 'check plugin/not_a_plugin.yaml'
    env: {REFINERY_PLUGIN_PATH: '{plugins}/not_a_plugin'}
    error: 'plugin/not_a_plugin\.yaml:4:\d+.*bad_not_a_plugin'
  - name: plugin_garbage_library
    args: 'check plugin/garbage_library.yaml'
    env: {REFINERY_PLUGIN_PATH: '{dir}/plugin/garbage'}
    error: 'plugin/garbage_library\.yaml:4:\d+.*librefinery_bad_garbage\.so'
  - name: plugin_missing_plugin_path
    args: 'check plugin/missing_plugin_path.yaml'
    error: 'plugin/missing_plugin_path\.yaml:4:\d+.*bad_anything.*no_such_folder'
  - name: plugin_baseline_unknown_setting
    args: 'check plugin/baseline_unknown_setting.yaml'
    error: 'plugin/baseline_unknown_setting\.yaml:4:\d+.*''spread'''
  - name: plugin_wrong_interface
    args: 'check plugin/wrong_interface.yaml'
    error: 'plugin/wrong_interface\.yaml:4:\d+.*ff'

  # --- weights ---------------------------------------------------------------
  # The weights loader (refinery train --out): each broken file given to `run --weights`.
  - name: weights_truncated
    args: 'run weights/learned.yaml --weights weights/truncated.yaml'
    error: 'weights/truncated\.yaml:\d+:\d+: malformed YAML'
  - name: weights_wrong_format
    args: 'run weights/learned.yaml --weights weights/wrong_format.yaml'
    error: 'weights/wrong_format\.yaml:1:\d+: format: not a weights file.*pytorch-state-dict'
  - name: weights_wrong_version
    args: 'run weights/learned.yaml --weights weights/wrong_version.yaml'
    error: 'weights/wrong_version\.yaml:2:\d+: version: weights file format version 3, but this Refinery reads version 1'
  - name: weights_wrong_features
    args: 'run weights/learned.yaml --weights weights/wrong_features.yaml'
    error: 'weights/wrong_features\.yaml:\d+:\d+: features: .*only in the file: \[obstruction_distance\]; only in the config: \[height\]'
  - name: weights_nan_theta
    args: 'run weights/learned.yaml --weights weights/nan_theta.yaml'
    error: 'weights/nan_theta\.yaml:10:\d+: samplers\.grasp_pose\.theta\.grasp_pose_left: weights must be finite'
  - name: weights_inf_theta
    args: 'run weights/learned.yaml --weights weights/inf_theta.yaml'
    error: 'weights/inf_theta\.yaml:14:\d+: samplers\.putdown_pose\.theta\.putdown_pose_left: weights must be finite'
  - name: weights_wrong_length
    args: 'run weights/learned.yaml --weights weights/wrong_length.yaml'
    error: 'weights/wrong_length\.yaml:10:\d+: theta\.grasp_pose_left: has 3 numbers, but the features .* give 2'
  - name: weights_missing_samplers
    args: 'run weights/learned.yaml --weights weights/missing_samplers.yaml'
    error: 'weights/missing_samplers\.yaml:\d+:\d+: missing required key ''samplers'''
  - name: weights_unknown_sampler
    args: 'run weights/learned.yaml --weights weights/unknown_sampler.yaml'
    error: 'weights/unknown_sampler\.yaml: samplers\.place_pose: the config has no sampler of that name'
  - name: weights_missing_sampler_entry
    args: 'run weights/learned.yaml --weights weights/missing_sampler_entry.yaml'
    error: 'weights/missing_sampler_entry\.yaml: samplers: missing required key ''putdown_pose'''
  - name: weights_not_a_mapping
    args: 'run weights/learned.yaml --weights weights/not_a_mapping.yaml'
    error: 'weights/not_a_mapping\.yaml:1:1: expected a mapping'
  - name: weights_empty
    args: 'run weights/learned.yaml --weights weights/empty.yaml'
    error: 'weights/empty\.yaml: the weights file is empty'
  - name: weights_theta_not_numbers
    args: 'run weights/learned.yaml --weights weights/theta_not_numbers.yaml'
    error: 'weights/theta_not_numbers\.yaml:10:\d+: .*expected a number, got ''lots'''
  - name: weights_unknown_key
    args: 'run weights/learned.yaml --weights weights/unknown_key.yaml'
    error: 'weights/unknown_key\.yaml:5:1: unknown key ''learning_rate'''
  - name: weights_version_not_a_number
    args: 'run weights/learned.yaml --weights weights/version_not_a_number.yaml'
    error: 'weights/version_not_a_number\.yaml:2:\d+: version: expected an integer'
  - name: weights_binary
    args: 'run weights/learned.yaml --weights weights/binary.yaml'
    error: 'weights/binary\.yaml:1:1: expected a mapping'
  - name: weights_bad_rules
    args: 'run weights/learned.yaml --weights weights/bad_rules.yaml'
    error: 'weights/bad_rules\.yaml:20:\d+: refinement_rules\.resample\.motion_failure/grasp_pose_left/own: expected \[tries, resolved\]'
  - name: weights_without_rules_for_a_learned_rule
    args: 'run weights/learned_rules.yaml --weights weights/without_rules.yaml'
    error: 'weights/without_rules\.yaml: no refinement_rules, but weights/learned_rules\.yaml has refinement\.return_rule: learned'
  - name: weights_none_for_a_learned_rule
    args: 'run weights/learned_rules.yaml'
    error: 'weights/learned_rules\.yaml: refinement\.return_rule: learned needs a weights file with refinement_rules'
  - name: weights_none_for_a_learned_rule_check
    args: 'check weights/learned_rules.yaml'
    error: 'weights/learned_rules\.yaml: refinement\.return_rule: learned needs a weights file with refinement_rules'
  - name: weights_missing_file
    args: 'check weights/missing_weights.yaml'
    error: 'weights/missing_weights\.yaml:4:\d+.*no_such_weights\.yaml'
