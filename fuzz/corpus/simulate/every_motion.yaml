name: every_motion
description: "one of each motion model and shape"
world:
  obstacles:
    - {type: polygon, vertices: [[4, 4], [5, 4], [4.5, 5]]}
    - {type: circle, center: [0.5, 4.0], radius: 0.2}
  moving:
    - shape: {type: rectangle, size: [0.4, 0.2]}
      motion: {type: constant, start: [0, 2.5], velocity: [0.25, 0], start_time: 0, end_time: 20, heading_deg: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: waypoints, points: [[1, 2], [2, 2], [3, 3]], speed: 0.3,
               dwell: [0, 1.0, 0], turn_rate_deg: 90, loop: true}
    - shape: {type: polygon, vertices: [[-0.2, -0.1], [0.2, -0.1], [0, 0.2]]}
      motion: {type: bounce, a: [1, 4], b: [4, 4], speed: 0.2}
    - shape: {type: rectangle, size: [0.3, 0.3]}
      motion: {type: track, samples: [[0, 1, 1], [2, 1.5, 1], [5, 2, 2]]}
  crowds:
    - {type: eth, file: data:pedestrians/biwi_eth.txt, radius: 0.2, time_offset: 255,
       translate: [0.5, 0], rotate_deg: 15, region: [0, 0, 10, 10], max_pedestrians: 4}
robot:
  rakes: 3
  rake: {front: 0.025, rear: 0.025, half_track: 0.03, width: 0.06, lambda: 1.1}
  hitch_spacing: 0.065
  speed: 0.4
  turn_rate_deg: 90
  max_joint_angle_deg: 60
sensor: {fov_deg: 270, angle_increment_deg: 2, range_min: 0.05, range_max: 2.0, noise_stddev: 0.01, pan_limit_deg: 45}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
  goal_tolerance: 0.1
planner:
  type: tangentbug
  params: {margin: 0.05, turn_left: false}
sim: {dt: 0.1, max_time: 30, max_steps: 300, seed: 7, stop_on_collision: false, scan_record_every: 0}
