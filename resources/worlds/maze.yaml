# An 8 m x 8 m serpentine maze of 1.5 m corridors, with a glass and a dark
# wall segment, a narrowing, and two children. Format: docs/worlds.md
version: 1
name: Maze
floor: [[0, 0], [8, 0], [8, 8], [0, 8]]

walls:
  - name: outer walls
    points: [[0, 0], [8, 0], [8, 8], [0, 8], [0, 0]]
    height: 2.0
  - name: wall A
    points: [[1.6, 0], [1.6, 6.4]]
    height: 2.0
  - name: wall B
    points: [[3.2, 1.6], [3.2, 4.0]]
    height: 2.0
  - name: wall B dark
    points: [[3.2, 4.0], [3.2, 5.6]]
    material: dark
    height: 2.0
  - name: wall B north
    points: [[3.2, 5.6], [3.2, 8]]
    height: 2.0
  - name: wall C
    points: [[4.8, 0], [4.8, 2.4]]
    height: 2.0
  - name: wall C glass
    points: [[4.8, 2.4], [4.8, 4.0]]
    material: glass
    height: 2.0
  - name: wall C north
    points: [[4.8, 4.0], [4.8, 6.4]]
    height: 2.0
  - name: wall D
    points: [[6.4, 1.6], [6.4, 8]]
    height: 2.0
  - name: narrowing
    points: [[3.2, 4.4], [3.9, 4.4]]
    height: 2.0

objects:
  - {type: box, class: toy, name: lost toy, pose: [0.3, 4.0, 0], size: [0.2, 0.2, 0.1]}
  - {type: cylinder, class: other, name: pillar, pose: [5.2, 5.0], radius: 0.15, height: 2.0}
  - {type: box, class: mat, name: mat, pose: [7.2, 4.0, 0], size: [1.0, 1.2, 0.02]}
  - {type: table, name: maze table, pose: [7.2, 7.3, 0], size: [0.8, 0.6], height: 0.5}

posters:
  - {name: P1, pose: [1.55, 3.0, 180], size: [0.8, 0.6], z: 0.9, pattern: 2}
  - {name: P2, pose: [3.15, 7.0, 180], size: [0.8, 0.6], z: 0.9, pattern: 9}
  - {name: P3, pose: [4.85, 1.2, 0], size: [0.8, 0.6], z: 0.9, pattern: 15}
  - {name: P4, pose: [6.45, 4.0, 0], size: [0.8, 0.6], z: 0.9, pattern: 26}
  - {name: P5, pose: [7.95, 6.5, 180], size: [0.8, 0.6], z: 0.9, pattern: 31}

places:
  - {name: entrance, pose: [0.8, 0.8, 90]}
  - {name: top left, pose: [0.8, 7.2, 0]}
  - {name: middle, pose: [4.0, 0.8, 0]}
  - {name: exit, pose: [7.2, 0.8, -90]}

children:
  - {name: Ivy, radius: 0.17, height: 1.0, behaviour: random, waypoints: [[2.4, 3.0]]}
  - {name: Jack, radius: 0.2, height: 1.1, behaviour: waypoints,
     waypoints: [[5.6, 1.0], [5.6, 7.0]]}

robot:
  start: [0.8, 0.8, 90]
