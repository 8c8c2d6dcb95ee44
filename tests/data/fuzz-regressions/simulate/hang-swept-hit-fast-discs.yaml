# Found by hand after cb2f748 (rakes <= 200, dt <= 0.25 s), probing the simulate target's
# per-input bound again: every value is inside the new ranges, yet 50 steps take 20 s in a
# Release build (`centibug run` on this file; ~50 s with the fixture crowd added). Each step
# tests every rake (200) against every moving obstacle near it (8 discs bouncing at the
# allowed 100 m/s along the chain: 25 m per step) over up to kMaxSubIntervals (1024)
# sub-intervals (World::SweptHit in src/world/world.cc, from Simulator::Run).
world:
  moving:
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 0.5], b: [13, 0.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 1.5], b: [13, 1.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 2.5], b: [13, 2.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 3.5], b: [13, 3.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 0.5], b: [13, 0.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 1.5], b: [13, 1.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 2.5], b: [13, 2.5], speed: 100}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 3.5], b: [13, 3.5], speed: 100}
robot: {rakes: 200}
task: {start: {x: 0, y: 0, heading_deg: 180}, goal: [100, 0]}
sim: {dt: 0.25, stop_on_collision: false, max_steps: 50}
