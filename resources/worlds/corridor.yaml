# A long bare school corridor, 40 m x 2.2 m: two parallel walls and nothing
# the LiDAR could place itself along, posters for the camera. In its middle
# 14 m both end walls lie beyond the LiDAR's 12 m: scan matching there knows
# the robot's distance to the walls and its heading, not how far along it is
# (the laser-degenerate case of issue 13). Format: docs/worlds.md
version: 1
name: Long corridor
floor: [[0, 0], [40, 0], [40, 2.2], [0, 2.2]]

walls:
  - name: corridor
    points: [[0, 0], [40, 0], [40, 2.2], [0, 2.2], [0, 0]]
    height: 2.6

posters:
  - {name: south 1, pose: [3.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 31}
  - {name: north 2, pose: [4.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 32}
  - {name: south 3, pose: [5.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 33}
  - {name: north 4, pose: [6.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 34}
  - {name: south 5, pose: [7.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 35}
  - {name: north 6, pose: [8.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 36}
  - {name: south 7, pose: [9.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 37}
  - {name: north 8, pose: [10.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 38}
  - {name: south 9, pose: [11.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 39}
  - {name: north 10, pose: [12.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 40}
  - {name: south 11, pose: [13.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 41}
  - {name: north 12, pose: [14.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 42}
  - {name: south 13, pose: [15.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 43}
  - {name: north 14, pose: [16.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 44}
  - {name: south 15, pose: [17.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 45}
  - {name: north 16, pose: [18.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 46}
  - {name: south 17, pose: [19.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 47}
  - {name: north 18, pose: [20.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 48}
  - {name: south 19, pose: [21.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 49}
  - {name: north 20, pose: [22.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 50}
  - {name: south 21, pose: [23.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 51}
  - {name: north 22, pose: [24.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 52}
  - {name: south 23, pose: [25.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 53}
  - {name: north 24, pose: [26.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 54}
  - {name: south 25, pose: [27.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 55}
  - {name: north 26, pose: [28.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 56}
  - {name: south 27, pose: [29.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 57}
  - {name: north 28, pose: [30.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 58}
  - {name: south 29, pose: [31.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 59}
  - {name: north 30, pose: [32.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 60}
  - {name: south 31, pose: [33.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 61}
  - {name: north 32, pose: [34.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 62}
  - {name: south 33, pose: [35.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 63}
  - {name: north 34, pose: [36.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 64}
  - {name: south 35, pose: [37.0, 0.05, 90], size: [0.8, 0.6], z: 1.1, pattern: 65}
  - {name: north 36, pose: [38.0, 2.15, -90], size: [0.8, 0.6], z: 1.1, pattern: 66}

places:
  - {name: west, pose: [13.0, 1.1, 0]}
  - {name: east, pose: [27.0, 1.1, 180]}

robot:
  start: [13.0, 1.1, 0]
