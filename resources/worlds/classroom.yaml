# A preschool classroom, 9 m x 7 m. Format: docs/worlds.md
version: 1
name: Sunflower classroom
floor: [[0, 0], [9, 0], [9, 7], [0, 7]]

walls:
  - name: outer walls
    points: [[0, 2.2], [0, 0], [9, 0], [9, 7], [4.5, 7]]
    height: 2.6
  - name: door side
    points: [[3.0, 7], [0, 7], [0, 3.8]]
    height: 2.6
  - name: window to the garden
    points: [[0, 2.2], [0, 3.8]]
    material: glass
    height: 2.0
  - name: glass door
    points: [[3.0, 7], [4.5, 7]]
    material: glass
  - name: dark wardrobe front
    points: [[9, 4.0], [9, 5.5]]
    material: dark
    thickness: 0.12

objects:
  - {type: table, name: craft table, pose: [3.0, 2.5, 0], size: [1.6, 0.8], height: 0.55}
  - {type: table, name: snack table, pose: [6.0, 2.5, 0], size: [1.6, 0.8], height: 0.55}
  - {type: table, name: round-corner table, pose: [5.0, 5.2, 90], size: [1.2, 0.7], height: 0.5}
  - {type: chair, pose: [2.4, 1.8, 90]}
  - {type: chair, pose: [3.6, 1.8, 90]}
  - {type: chair, pose: [2.4, 3.2, -90]}
  - {type: chair, pose: [6.6, 3.2, -90]}
  - {type: chair, pose: [5.4, 1.8, 90]}
  - {type: box, class: shelf, name: book shelf, pose: [8.7, 1.5, 0], size: [0.4, 1.8, 1.2]}
  - {type: box, class: cubby, name: coat cubbies, pose: [1.2, 6.75, 0], size: [1.8, 0.4, 1.0]}
  - {type: box, class: shelf, name: toy shelf, pose: [7.0, 6.75, 0], size: [1.5, 0.4, 0.9], color: [120, 170, 220]}
  - {type: box, class: mat, name: reading mat, pose: [7.2, 4.7, 0], size: [1.6, 1.2, 0.02]}
  - {type: box, class: book, name: picture book, pose: [4.4, 3.9, 30], size: [0.25, 0.2, 0.03]}
  - {type: cylinder, class: toy, name: toy drum, pose: [1.5, 4.6], radius: 0.12, height: 0.12}
  - {type: box, class: toy, name: building blocks, pose: [7.6, 3.6, 15], size: [0.3, 0.3, 0.1]}
  - {type: cylinder, class: other, name: plant pot, pose: [0.5, 0.5], radius: 0.2, height: 0.9, material: dark}

posters:
  - {name: alphabet, pose: [4.5, 0.05, 90], size: [1.2, 0.8], z: 0.9, pattern: 11}
  - {name: numbers, pose: [8.95, 3.0, 180], size: [0.8, 0.6], z: 0.9, pattern: 23}
  - {name: animals, pose: [6.5, 6.95, -90], size: [1.0, 0.7], z: 1.1, pattern: 37}
  - {name: weather chart, pose: [0.05, 5.5, 0], size: [0.7, 0.7], z: 1.0, pattern: 41}

places:
  - {name: door, pose: [3.75, 6.3, 90]}
  - {name: reading corner, pose: [7.2, 4.7, 0]}
  - {name: craft table, pose: [3.0, 1.3, 90]}
  - {name: charging dock, pose: [1.0, 1.0, 0]}

children:
  - {name: Mia, radius: 0.18, height: 1.0, behaviour: random, waypoints: [[1.5, 5.5]]}
  - {name: Leo, radius: 0.2, height: 1.1, speed: [0.4, 1.0], behaviour: waypoints,
     waypoints: [[4.5, 1.0], [7.5, 1.2], [7.5, 4.0], [4.5, 4.0]]}
  - {name: Ava, radius: 0.16, height: 0.95, behaviour: random, waypoints: [[6.0, 4.2]]}

robot:
  start: [1.0, 1.0, 0]
