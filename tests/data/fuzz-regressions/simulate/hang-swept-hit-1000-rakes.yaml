# Found by hand while checking the simulate target's per-input bound (docs/fuzzing.md):
# every value is inside its documented range, yet 50 steps take 426 s in a Release build
# (`centibug run` with sim.max_steps 50): each step tests every rake (1000, a 65 m chain)
# against every moving obstacle near it (8 discs bouncing along the chain at 10 m/s, the
# fixture crowd's 12 pedestrians) over up to kMaxSubIntervals (1024) sub-intervals of a
# 10 s step (World::SweptHit from Simulator::Run).
world:
  moving:
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 1.5], b: [64, 1.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 2.5], b: [64, 2.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 3.5], b: [64, 3.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 4.5], b: [64, 4.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 5.5], b: [64, 5.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 6.5], b: [64, 6.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 7.5], b: [64, 7.5], speed: 10}
    - shape: {type: circle, radius: 0.15}
      motion: {type: bounce, a: [1, 8.5], b: [64, 8.5], speed: 10}
  crowds:
    - {type: eth, file: data:pedestrians/biwi_eth.txt, radius: 0.25, time_offset: 250}
robot: {rakes: 1000}
task: {start: {x: 0, y: 0, heading_deg: 180}, goal: [100, 0]}
sim: {dt: 10, stop_on_collision: false}
