name: canon
scenarios:
  - ../../../../scenarios/*.yaml
planners: all
seeds: [1]
