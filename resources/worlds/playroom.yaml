# A cluttered playroom, 6.5 m x 5.5 m: toys everywhere, low mats, cubbies,
# a glass door, a dark sofa, six children. Format: docs/worlds.md
version: 1
name: Rainbow playroom
floor: [[0, 0], [6.5, 0], [6.5, 5.5], [0, 5.5]]

walls:
  - name: outer walls
    points: [[4.0, 5.5], [0, 5.5], [0, 0], [6.5, 0], [6.5, 5.5], [5.2, 5.5]]
    height: 2.5
  - name: glass door to the hall
    points: [[4.0, 5.5], [5.2, 5.5]]
    material: glass
    height: 2.1
  - name: dark sofa back
    points: [[0.1, 3.2], [0.1, 4.8]]
    material: dark
    thickness: 0.2
    height: 0.8

objects:
  - {type: box, class: other, name: dark sofa seat, pose: [0.45, 4.0, 0], size: [0.6, 1.6, 0.4], material: dark, color: [40, 40, 55]}
  - {type: table, name: play table, pose: [3.2, 2.6, 20], size: [1.2, 0.7], height: 0.5}
  - {type: table, name: small round-ish table, pose: [5.2, 1.2, 0], size: [0.7, 0.7], height: 0.45}
  - {type: chair, pose: [2.6, 2.0, 110]}
  - {type: chair, pose: [3.9, 3.2, -70]}
  - {type: chair, pose: [5.2, 0.6, 90]}
  - {type: chair, pose: [4.6, 1.3, 0], size: [0.28, 0.28], seat_height: 0.26, back_height: 0.5, color: [230, 90, 90]}
  - {type: box, class: cubby, name: cubby wall, pose: [3.2, 0.22, 0], size: [2.4, 0.4, 1.0]}
  - {type: box, class: shelf, name: tall shelf, pose: [6.28, 3.4, 0], size: [0.4, 1.4, 1.6], color: [150, 100, 60]}
  # Above the laser plane: the LiDAR passes under it, the camera and the robot's body do not.
  - {type: box, class: shelf, name: wall-mounted shelf, pose: [0.22, 2.3, 0], size: [0.34, 1.0, 0.25], z: 0.5, color: [200, 160, 110]}
  - {type: box, class: shelf, name: low shelf, pose: [1.6, 5.28, 0], size: [1.6, 0.4, 0.7], color: [120, 200, 160]}
  - {type: box, class: mat, name: puzzle mat, pose: [1.6, 1.6, 0], size: [1.8, 1.8, 0.02], color: [240, 170, 60]}
  - {type: box, class: mat, name: reading rug, pose: [4.9, 4.3, 10], size: [1.4, 1.0, 0.015], color: [90, 140, 220]}
  - {type: box, class: book, name: open book, pose: [1.3, 1.9, 40], size: [0.3, 0.22, 0.02]}
  - {type: box, class: book, name: picture book, pose: [4.5, 4.1, -15], size: [0.22, 0.18, 0.03]}
  - {type: box, class: toy, name: block tower, pose: [2.0, 1.2, 10], size: [0.2, 0.2, 0.15]}
  - {type: box, class: toy, name: toy truck, pose: [1.0, 2.6, 70], size: [0.3, 0.15, 0.12], color: [250, 200, 30]}
  - {type: box, class: toy, name: shape sorter, pose: [5.6, 2.6, 0], size: [0.25, 0.25, 0.18], color: [60, 170, 230]}
  - {type: box, class: toy, name: toy kitchen, pose: [5.9, 4.9, 0], size: [0.8, 0.4, 0.9], color: [240, 140, 180]}
  - {type: cylinder, class: toy, name: ball, pose: [2.4, 3.8], radius: 0.1, height: 0.2, color: [230, 40, 40]}
  - {type: cylinder, class: toy, name: drum, pose: [3.6, 4.5], radius: 0.14, height: 0.16}
  - {type: cylinder, class: toy, name: stacking rings, pose: [1.1, 0.9], radius: 0.08, height: 0.14, color: [150, 60, 190]}
  - {type: cylinder, class: toy, name: rocking horse body, pose: [2.9, 4.8], radius: 0.25, height: 0.6, color: [200, 120, 60]}
  - {type: cylinder, class: other, name: bean bag, pose: [0.8, 4.9], radius: 0.35, height: 0.35, color: [90, 200, 120]}
  - {type: cylinder, class: other, name: bin, pose: [6.1, 0.4], radius: 0.18, height: 0.5, material: dark}

posters:
  - {name: colours, pose: [6.45, 1.8, 180], size: [0.9, 0.7], z: 0.9, pattern: 5}
  - {name: alphabet train, pose: [2.5, 5.45, -90], size: [1.5, 0.5], z: 1.0, pattern: 17}
  - {name: shapes, pose: [0.05, 1.6, 0], size: [0.8, 0.8], z: 0.9, pattern: 29}
  - {name: animals, pose: [3.2, 0.43, 90], size: [1.0, 0.6], z: 1.1, pattern: 43}

places:
  - {name: door, pose: [4.6, 4.9, 90]}
  - {name: puzzle mat, pose: [1.6, 1.6, 0]}
  - {name: sofa, pose: [1.3, 4.0, 180]}
  - {name: kitchen corner, pose: [5.2, 3.6, 45]}
  - {name: charging dock, pose: [0.6, 0.6, 45]}

children:
  - {name: Noah, radius: 0.17, height: 0.95, behaviour: random, waypoints: [[1.5, 3.0]]}
  - {name: Emma, radius: 0.2, height: 1.05, behaviour: random, speed: [0.3, 0.9], waypoints: [[4.5, 3.6]]}
  - {name: Liam, radius: 0.22, height: 1.15, behaviour: waypoints, speed: [0.5, 1.2],
     waypoints: [[1.0, 1.2], [4.2, 1.0], [5.0, 3.0], [2.0, 3.4]]}
  - {name: Olivia, radius: 0.16, height: 0.9, behaviour: random, pause: [1.0, 5.0], waypoints: [[5.5, 2.0]]}
  - {name: Lucas, radius: 0.19, height: 1.0, behaviour: random, cross_robot_path: 0.5, waypoints: [[2.2, 4.4]]}
  - {name: Sofia, radius: 0.18, height: 1.1, behaviour: waypoints, waypoints: [[4.0, 4.6], [1.5, 2.6]]}

robot:
  start: [0.6, 0.6, 45]
