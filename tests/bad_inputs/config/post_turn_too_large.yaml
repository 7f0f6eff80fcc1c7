robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: obstructed_pick_place, cardinal_posts: true, post_turn: 90}
