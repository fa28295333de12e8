# Pattern 1 of the paper (Fig. 11): the ladder 2 m from the sensor along
# its optical axis (sensor x), climbing face toward the sensor, in a
# cluttered room (floor, walls, drums, boxes) like the paper's Figs. 2 to 7.
name: pattern1
seed: 1
sensor:
  height_m: 1.2
  noise_sigma_m: 0.01
room:
  x_m: [-2.5, 4.5]
  y_m: [-3.0, 3.0]
  wall_height_m: 3.2
objects:
  - {type: drum, center_m: [2.6, 1.3], radius_m: 0.29, height_m: 0.88}
  - {type: drum, center_m: [1.4, -1.6], radius_m: 0.29, height_m: 0.88}
  - {type: drum, center_m: [3.4, -1.2], radius_m: 0.29, height_m: 0.88}
  - {type: box, center_m: [3.2, 1.9, 0.4], size_m: [0.6, 0.8, 0.8], yaw_deg: 15}
  - {type: box, center_m: [1.0, 1.7, 0.25], size_m: [0.5, 0.4, 0.5], yaw_deg: 40}
  - {type: box, center_m: [3.9, 0.1, 0.6], size_m: [0.8, 1.2, 1.2]}
  - {type: pipe, from_m: [4.3, -3.0, 2.6], to_m: [4.3, 3.0, 2.6], radius_m: 0.06}
ladders:
  - position_m: [2.0, 0.0]
    yaw_deg: 90      # model x (rungs) along sensor y: the climbing face looks at the sensor
    lean_deg: 0
