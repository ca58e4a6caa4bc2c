# Two classrooms joined by a 1.4 m wide, 6 m long corridor with a glass
# partition. Format: docs/worlds.md
version: 1
name: Two rooms and a corridor
floor: [[0, 0], [6, 0], [6, 1.8], [12, 1.8], [12, 0], [18, 0], [18, 5], [12, 5],
        [12, 3.2], [6, 3.2], [6, 5], [0, 5]]

walls:
  - name: room A
    points: [[6, 1.8], [6, 0], [0, 0], [0, 5], [6, 5], [6, 3.2]]
    height: 2.6
  - name: corridor south
    points: [[6, 1.8], [8.5, 1.8]]
    height: 2.6
  - name: corridor glass partition
    points: [[8.5, 1.8], [10.5, 1.8]]
    material: glass
    height: 2.6
  - name: corridor south east
    points: [[10.5, 1.8], [12, 1.8]]
    height: 2.6
  - name: corridor north
    points: [[6, 3.2], [12, 3.2]]
    height: 2.6
  - name: room B
    points: [[12, 3.2], [12, 5], [18, 5], [18, 0], [12, 0], [12, 1.8]]
    height: 2.6
  - name: dark lockers
    points: [[17.9, 1.0], [17.9, 2.5]]
    material: dark
    thickness: 0.15
    height: 1.8

objects:
  # Room A: a small classroom
  - {type: table, name: A table 1, pose: [2.0, 1.6, 0], size: [1.4, 0.7], height: 0.55}
  - {type: table, name: A table 2, pose: [2.0, 3.5, 0], size: [1.4, 0.7], height: 0.55}
  - {type: chair, pose: [1.5, 1.0, 90]}
  - {type: chair, pose: [2.5, 1.0, 90]}
  - {type: chair, pose: [1.5, 4.1, -90]}
  - {type: box, class: shelf, name: A shelf, pose: [5.75, 4.2, 0], size: [0.4, 1.2, 1.2]}
  - {type: box, class: mat, name: A mat, pose: [4.4, 1.2, 0], size: [1.2, 1.0, 0.02]}
  - {type: box, class: toy, name: A blocks, pose: [4.2, 3.8, 0], size: [0.25, 0.25, 0.12]}
  # Corridor: a bench and a low toy box against the wall
  - {type: box, class: other, name: corridor bench, pose: [7.5, 3.0, 0], size: [1.2, 0.3, 0.4]}
  - {type: box, class: toy, name: corridor toy car, pose: [9.6, 2.0, 30], size: [0.25, 0.12, 0.1]}
  # Room B: play area
  - {type: table, name: B table, pose: [15.0, 2.5, 90], size: [1.2, 0.7], height: 0.5}
  - {type: chair, pose: [14.4, 2.5, 0]}
  - {type: chair, pose: [15.6, 2.5, 180]}
  - {type: box, class: cubby, name: B cubbies, pose: [15.0, 4.78, 0], size: [2.4, 0.4, 1.0]}
  - {type: box, class: mat, name: B mat, pose: [13.6, 1.0, 0], size: [1.4, 1.2, 0.02]}
  - {type: cylinder, class: toy, name: B ball, pose: [16.8, 1.2], radius: 0.11, height: 0.22}
  - {type: box, class: book, name: B book, pose: [13.4, 1.2, 20], size: [0.25, 0.2, 0.03]}

posters:
  - {name: A alphabet, pose: [3.0, 4.95, -90], size: [1.2, 0.7], z: 1.0, pattern: 3}
  - {name: A numbers, pose: [0.05, 2.5, 0], size: [0.8, 0.6], z: 0.9, pattern: 8}
  - {name: corridor timetable, pose: [7.0, 3.15, -90], size: [0.6, 0.8], z: 1.0, pattern: 13}
  - {name: corridor art, pose: [11.3, 1.85, 90], size: [0.8, 0.6], z: 1.0, pattern: 21}
  - {name: B animals, pose: [17.95, 3.8, 180], size: [0.9, 0.7], z: 1.0, pattern: 34}
  - {name: B weather, pose: [15.0, 0.05, 90], size: [1.0, 0.7], z: 1.1, pattern: 55}

places:
  - {name: room A, pose: [3.0, 2.5, 0]}
  - {name: corridor, pose: [9.0, 2.5, 0]}
  - {name: room B, pose: [15.0, 1.2, 0]}
  - {name: lockers, pose: [17.0, 1.8, 0]}
  - {name: charging dock, pose: [0.8, 0.8, 0]}

children:
  - {name: Ella, radius: 0.18, height: 1.0, behaviour: random, waypoints: [[4.0, 2.5]]}
  - {name: Max, radius: 0.21, height: 1.15, speed: [0.6, 1.2], behaviour: waypoints,
     waypoints: [[4.5, 2.5], [9.0, 2.5], [14.0, 3.5], [9.0, 2.5]]}
  - {name: Zoe, radius: 0.16, height: 0.92, behaviour: random, waypoints: [[16.0, 3.5]]}
  - {name: Ben, radius: 0.2, height: 1.05, behaviour: random, waypoints: [[13.0, 3.8]]}

robot:
  start: [0.8, 0.8, 0]
