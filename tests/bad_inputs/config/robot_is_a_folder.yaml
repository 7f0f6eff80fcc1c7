robot: .
domain: {plugin: pick_place}
problem: {scenario: paper, number: 1}
